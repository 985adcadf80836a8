#include "plugin/declaration_check.hpp"

#include <algorithm>
#include <span>
#include <string_view>
#include <vector>

namespace aolab {
namespace {

std::optional<std::string> radius_problem(std::span<const ParamInfo> params) {
  const auto is_radius = [](const ParamInfo& param) { return param.role == ParamRole::Radius; };
  if (std::count_if(params.begin(), params.end(), is_radius) > 1) return "declares more than one parameter of role radius";
  for (const ParamInfo& param : params)
    if (is_radius(param) && (param.type != ParamType::Float || param.unit != std::string_view("m")))
      return "parameter '" + std::string(param.id) + "' of role radius must be a float in metres (unit \"m\")";
  return std::nullopt;
}

std::vector<std::string_view> choices_of(const ParamInfo& param) {
  if (param.type == ParamType::Bool) return {"false", "true"};
  return {param.choices, param.choices + param.choice_count};
}

std::optional<std::string> condition_problem(std::span<const ParamInfo> params, const SlotInfo& slot) {
  const ParamCondition& condition = slot.required_when;
  if (!condition.param) return std::nullopt;
  const std::string where = "input '" + std::string(slot.name) + "' is required when " + condition.param + " = " +
                            (condition.choice ? condition.choice : "(null)");
  if (!slot.optional) return where + ", but it is not optional";
  const auto param = std::find_if(params.begin(), params.end(),
                                  [&](const ParamInfo& p) { return p.id == std::string_view(condition.param); });
  if (param == params.end() || (param->type != ParamType::Enum && param->type != ParamType::Bool))
    return where + ", but the plugin declares no enum or bool parameter '" + condition.param + "'";
  const std::vector<std::string_view> choices = choices_of(*param);
  if (!condition.choice || std::find(choices.begin(), choices.end(), condition.choice) == choices.end())
    return where + ", which is not one of its choices";
  return std::nullopt;
}

std::optional<std::string> foveated_count_problem(std::span<const ParamInfo> params, const char* foveated_count) {
  if (!foveated_count) return std::nullopt;
  const auto param = std::find_if(params.begin(), params.end(),
                                  [&](const ParamInfo& p) { return p.id == std::string_view(foveated_count); });
  if (param == params.end() || param->type != ParamType::Int || param->role != ParamRole::Cost)
    return "foveated_count names '" + std::string(foveated_count) + "', which is no int parameter of role cost";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> declaration_problem(const PluginDescriptor& plugin) {
  const std::span<const ParamInfo> params(plugin.params, plugin.param_count);
  if (std::optional<std::string> problem = radius_problem(params)) return problem;
  if (std::optional<std::string> problem = foveated_count_problem(params, plugin.foveated_count)) return problem;
  for (const SlotInfo& slot : std::span(plugin.inputs, plugin.input_count))
    if (std::optional<std::string> problem = condition_problem(params, slot)) return problem;
  return std::nullopt;
}

}  // namespace aolab
