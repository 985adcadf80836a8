// A minimal streaming JSON writer: enough for reports, no parsing.
#pragma once

#include <ostream>
#include <string_view>
#include <vector>

namespace aolab {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }
  JsonWriter& key(std::string_view name);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& value(double number);
  JsonWriter& value(bool flag);
  JsonWriter& value(int number) { return value(static_cast<double>(number)); }
  JsonWriter& value(std::size_t number) { return value(static_cast<double>(number)); }
  template <class T>
  JsonWriter& field(std::string_view name, const T& v) { return key(name).value(v); }
  JsonWriter& numbers(const float* values, int count);

 private:
  JsonWriter& open(char bracket);
  JsonWriter& close(char bracket);
  void separate();
  void indent();

  std::ostream& out_;
  std::vector<bool> first_in_level_;
  bool after_key_ = false;
};

}  // namespace aolab
