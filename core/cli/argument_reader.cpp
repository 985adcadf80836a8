#include "cli/argument_reader.hpp"

#include "cli/usage_error.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace aolab {

const std::string& ArgumentReader::value_of(const std::string& option) {
  if (done()) throw UsageError(option + " expects a value");
  if (args_[index_].starts_with("--"))
    throw UsageError(option + " expects a value, got the option '" + args_[index_] + "'");
  return next();
}

int parse_count(const std::string& option, const std::string& text, int minimum, int maximum) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc() && end == text.data() + text.size() && value >= minimum && value <= maximum) return value;
  if (maximum == std::numeric_limits<int>::max())
    throw UsageError(option + " expects an integer >= " + std::to_string(minimum) + ", got '" + text + "'");
  throw UsageError(option + " expects an integer from " + std::to_string(minimum) + " to " + std::to_string(maximum) +
                   ", got '" + text + "'");
}

float parse_positive(const std::string& option, const std::string& text) {
  float value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !(value > 0) || !std::isfinite(value))
    throw UsageError(option + " expects a finite number > 0, got '" + text + "'");
  return value;
}

double parse_budget(const std::string& option, const std::string& text) {
  parse_positive(option, text);
  return std::stod(text);
}

}  // namespace aolab
