#include "pipeline/config_rebind.hpp"

#include "pipeline/input_wiring.hpp"

#include <algorithm>
#include <stdexcept>

namespace aolab {
namespace {

const PluginDescriptor& declaration(const PluginRegistry& plugins, const std::string& id) {
  const PluginDescriptor* plugin = plugins.find(id);
  if (!plugin) throw std::logic_error("plugin '" + id + "' is gone from the registry");
  return *plugin;
}

std::vector<double> clamped(std::vector<double> values, const ParamInfo& param) {
  const double max = param.type == ParamType::Enum ? param.choice_count - 1.0 : param.max;
  for (double& value : values) value = std::clamp(value, param.min, max);
  return values;
}

}  // namespace

ParamValues carried_params(const ParamValues& old, const PluginDescriptor& plugin) {
  ParamValues values = ParamValues::defaults(plugin);
  for (std::uint32_t i = 0; i < plugin.param_count; ++i) {
    const ParamInfo& param = plugin.params[i];
    if (!old.has(param.id)) continue;
    const int index = old.index_of(param.id);
    if (old.plugin->params[index].type == param.type) values.values[i] = clamped(old.values[index], param);
  }
  return values;
}

PipelineConfig rebind_plugins(PipelineConfig config, const PluginRegistry& plugins) {
  for (PassConfig& pass : config.passes) {
    pass.descriptor = &declaration(plugins, pass.plugin);
    pass.params = carried_params(pass.params, *pass.descriptor);
    if (pass.base) pass.base->params = carried_params(pass.base->params, declaration(plugins, pass.base->plugin));
  }
  check_wiring(config);
  return config;
}

}  // namespace aolab
