#include "pipeline/json_writer.hpp"

#include <cmath>
#include <cstdio>

namespace aolab {

void JsonWriter::indent() {
  out_ << '\n';
  for (std::size_t i = 0; i < first_in_level_.size(); ++i) out_ << "  ";
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (first_in_level_.empty()) return;
  if (!first_in_level_.back()) out_ << ',';
  first_in_level_.back() = false;
  indent();
}

JsonWriter& JsonWriter::open(char bracket) {
  separate();
  out_ << bracket;
  first_in_level_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::close(char bracket) {
  const bool empty = first_in_level_.back();
  first_in_level_.pop_back();
  if (!empty) indent();
  out_ << bracket;
  if (first_in_level_.empty()) out_ << '\n';
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  value(name);
  out_ << ": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view text) {
  separate();
  out_ << '"';
  for (char c : text) {
    if (c == '"' || c == '\\') out_ << '\\' << c;
    else if (c == '\n') out_ << "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out_ << escaped;
    } else out_ << c;
  }
  out_ << '"';
  return *this;
}

JsonWriter& JsonWriter::value(double number) {
  separate();
  if (!std::isfinite(number)) {
    out_ << "null";
    return *this;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", number);
  out_ << text;
  return *this;
}

JsonWriter& JsonWriter::value(bool flag) {
  separate();
  out_ << (flag ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::numbers(const float* values, int count) {
  separate();
  out_ << '[';
  for (int i = 0; i < count; ++i) {
    char text[32];
    std::snprintf(text, sizeof text, "%s%.9g", i ? ", " : "", static_cast<double>(values[i]));
    out_ << text;
  }
  out_ << ']';
  return *this;
}

}  // namespace aolab
