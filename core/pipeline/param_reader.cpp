#include "pipeline/param_reader.hpp"

#include "io/config_error.hpp"
#include "io/config_values.hpp"
#include "io/did_you_mean.hpp"
#include "pipeline/descriptor_lookup.hpp"

#include <algorithm>
#include <vector>

namespace aolab {
namespace {

double read_choice(const ConfigNode& node, const ParamInfo& param) {
  const std::vector<std::string_view> choices(param.choices, param.choices + param.choice_count);
  const std::string text = node.yaml().IsScalar() ? node.yaml().Scalar() : "";
  const auto choice = std::find(choices.begin(), choices.end(), text);
  if (choice == choices.end())
    node.fail(node.key() + " must be one of " + list_names(choices) + ", got " + node.describe() +
              did_you_mean(text, choices));
  return static_cast<double>(choice - choices.begin());
}

std::vector<double> read_float_list(const ConfigNode& node, const NumberRange& range) {
  if (!node.yaml().IsSequence()) node.fail(node.key() + " must be a list of numbers, got " + node.describe());
  std::vector<double> values;
  for (const ConfigNode& element : node.elements()) values.push_back(read_number(element, range));
  return values;
}

std::vector<double> read_value(const ConfigNode& node, const ParamInfo& param) {
  const NumberRange range{param.min, param.max, param.unit ? param.unit : ""};
  switch (param.type) {
    case ParamType::Float: return {read_number(node, range)};
    case ParamType::Int: return {read_integer(node, range)};
    case ParamType::Bool: return {read_bool(node) ? 1.0 : 0.0};
    case ParamType::Enum: return {read_choice(node, param)};
    case ParamType::FloatList: return read_float_list(node, range);
  }
  node.fail(node.key() + " has a parameter type this build does not know");
}

}  // namespace

ParamValues read_params(const std::optional<ConfigNode>& params, const PluginDescriptor& plugin,
                        const std::string& key_prefix) {
  ParamValues values = ParamValues::defaults(plugin);
  if (!params) return values;
  params->expect_map();
  const std::span<const ParamInfo> declared = params_of(plugin);
  for (const ConfigNode::Entry& entry : params->renamed(key_prefix).entries()) {
    const auto param =
        std::find_if(declared.begin(), declared.end(), [&](const ParamInfo& info) { return info.id == entry.name; });
    if (param == declared.end())
      throw ConfigError(entry.name_location, "unknown parameter '" + entry.value.key() + "' of plugin '" + plugin.id +
                                                 "'" + did_you_mean(entry.name, param_ids(plugin)));
    values.values[param - declared.begin()] = read_value(entry.value, *param);
  }
  return values;
}

}  // namespace aolab
