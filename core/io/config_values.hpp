// Readers for the leaf values of a config. Each fails naming the node's key and what it expected.
#pragma once

#include "io/config_node.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <string>
#include <string_view>

namespace aolab {

struct NumberRange {  // inclusive at both ends
  double min;
  double max;
  std::string_view unit;  // shown after the range: "[0.01, 100] m"
};

// The shortest text that reads back as `value`: "0.01", "100", "2.5".
std::string format_number(double value);
std::string format_number(float value);

std::string read_name(const ConfigNode& node);  // any non-empty scalar
double read_number(const ConfigNode& node);
double read_number(const ConfigNode& node, const NumberRange& range);
double read_integer(const ConfigNode& node, const NumberRange& range);  // a number with no fraction
bool read_bool(const ConfigNode& node);                                 // true or false
glm::vec3 read_vec3(const ConfigNode& node);                            // a list of 3 numbers
glm::vec2 read_vec2(const ConfigNode& node, const NumberRange& range);  // a list of 2, each in range

}  // namespace aolab
