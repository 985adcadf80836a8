// Command-line arguments read one at a time, and the option values every command parses alike.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <string>

namespace aolab {

// Reads the next option's value, or throws UsageError naming the option.
class ArgumentReader {
 public:
  explicit ArgumentReader(std::span<const std::string> args) : args_(args) {}
  bool done() const { return index_ >= args_.size(); }
  const std::string& next() { return args_[index_++]; }
  const std::string& value_of(const std::string& option);

 private:
  std::span<const std::string> args_;
  std::size_t index_ = 0;
};

// An integer from `minimum` to `maximum`, or a UsageError naming the option and the range.
int parse_count(const std::string& option, const std::string& text, int minimum,
                int maximum = std::numeric_limits<int>::max());
float parse_positive(const std::string& option, const std::string& text);
// A time budget in ms, checked as parse_positive does, at double precision (0.001 stays 0.001).
double parse_budget(const std::string& option, const std::string& text);

}  // namespace aolab
