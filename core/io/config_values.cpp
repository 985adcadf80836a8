#include "io/config_values.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

namespace aolab {
namespace {

std::optional<double> parse_number(const ConfigNode& node) {
  if (!node.yaml().IsScalar()) return std::nullopt;
  const std::string& text = node.yaml().Scalar();
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  // from_chars also reads "inf" and "nan", which no parameter can use.
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

template <class Number>
std::string shortest_text(Number value) {
  std::array<char, 32> text{};
  const auto [end, error] = std::to_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() ? std::string(text.data(), end) : std::to_string(value);
}

double require_in_range(const ConfigNode& node, double value, const NumberRange& range) {
  if (value >= range.min && value <= range.max) return value;
  // Appended in place: GCC 12 at -O3 reports a false -Wrestrict for `"literal" + std::string`.
  std::string message = node.key();
  message.append(" = ").append(node.yaml().Scalar()).append(" is out of range [").append(format_number(range.min));
  message.append(", ").append(format_number(range.max)).append("]");
  if (!range.unit.empty()) message.append(" ").append(range.unit);
  node.fail(message);
}

}  // namespace

std::string format_number(double value) { return shortest_text(value); }
std::string format_number(float value) { return shortest_text(value); }

std::string read_name(const ConfigNode& node) {
  if (!node.yaml().IsScalar() || node.yaml().Scalar().empty())
    node.fail(node.key() + " must be a name, got " + node.describe());
  return node.yaml().Scalar();
}

double read_number(const ConfigNode& node) {
  const std::optional<double> value = parse_number(node);
  if (!value) node.fail(node.key() + " must be a number, got " + node.describe());
  return *value;
}

double read_number(const ConfigNode& node, const NumberRange& range) {
  return require_in_range(node, read_number(node), range);
}

double read_integer(const ConfigNode& node, const NumberRange& range) {
  const std::optional<double> value = parse_number(node);
  if (!value || *value != std::trunc(*value)) node.fail(node.key() + " must be an integer, got " + node.describe());
  return require_in_range(node, *value, range);
}

bool read_bool(const ConfigNode& node) {
  const std::string text = node.yaml().IsScalar() ? node.yaml().Scalar() : "";
  if (text != "true" && text != "false") node.fail(node.key() + " must be true or false, got " + node.describe());
  return text == "true";
}

namespace {

std::vector<ConfigNode> list_of(const ConfigNode& node, std::size_t count) {
  const std::vector<ConfigNode> elements = node.yaml().IsSequence() ? node.elements() : std::vector<ConfigNode>{};
  if (elements.size() != count)
    node.fail(node.key() + " must be a list of " + std::to_string(count) + " numbers, got " + node.describe());
  return elements;
}

}  // namespace

glm::vec3 read_vec3(const ConfigNode& node) {
  const std::vector<ConfigNode> elements = list_of(node, 3);
  return {read_number(elements[0]), read_number(elements[1]), read_number(elements[2])};
}

glm::vec2 read_vec2(const ConfigNode& node, const NumberRange& range) {
  const std::vector<ConfigNode> elements = list_of(node, 2);
  return {read_number(elements[0], range), read_number(elements[1], range)};
}

}  // namespace aolab
