#include "pipeline/technique_switch.hpp"

#include <algorithm>
#include <optional>

#include "pipeline/config_rebind.hpp"
#include "pipeline/descriptor_lookup.hpp"
#include "pipeline/input_wiring.hpp"

namespace aolab {

namespace {

bool produces_ao(const PluginDescriptor& plugin) { return find_slot(outputs_of(plugin), "ao") != nullptr; }

// The last pass before `pass` with an output named `slot` of `format`.
std::optional<InputBinding> producer_of(const PipelineConfig& config, int pass, const SlotInfo& slot) {
  for (int i = pass - 1; i >= 0; --i) {
    const SlotInfo* output = find_slot(outputs_of(*config.passes[i].descriptor), slot.name);
    if (output && output->format == slot.format) return InputBinding{slot.name, config.passes[i].name, slot.name, {}};
  }
  return std::nullopt;
}

// The bindings `plugin` gets at `pass`: the pass's own where the slot matches, else a producer
// by name; empty when a required input (of the plugin or of `base`) finds none.
std::optional<std::vector<InputBinding>> wire_inputs(const PipelineConfig& config, int pass,
                                                     const PluginDescriptor& plugin, const PluginDescriptor* base) {
  const PassConfig& current = config.passes[pass];
  std::vector<InputBinding> wired;
  for (const SlotInfo& slot : inputs_of(plugin)) {
    const bool required = !slot.optional || (base && find_slot(inputs_of(*base), slot.name) &&
                                             !find_slot(inputs_of(*base), slot.name)->optional);
    const auto own = std::find_if(current.inputs.begin(), current.inputs.end(),
                                  [&](const InputBinding& input) { return input.slot == slot.name; });
    if (own != current.inputs.end())
      wired.push_back(*own);
    else if (std::optional<InputBinding> found = producer_of(config, pass, slot))
      wired.push_back(*found);
    else if (required)
      return std::nullopt;
  }
  return wired;
}

const PluginDescriptor* base_for(const PassConfig& pass, const PluginDescriptor& plugin) {
  if (!plugin.wraps_base) return nullptr;
  return pass.base ? pass.base->params.plugin : pass.descriptor;
}

std::vector<const PluginDescriptor*> matching(const PluginRegistry& plugins, auto&& accepts) {
  std::vector<const PluginDescriptor*> found;
  for (const PluginRegistry::Entry& entry : plugins.entries())
    if (accepts(*entry.descriptor)) found.push_back(entry.descriptor);
  return found;
}

}  // namespace

std::vector<const PluginDescriptor*> compatible_techniques(const PipelineConfig& config, int pass,
                                                           const PluginRegistry& plugins) {
  const PassConfig& current = config.passes[pass];
  return matching(plugins, [&](const PluginDescriptor& plugin) {
    if (!(plugin.base_technique || plugin.wraps_base) || !produces_ao(plugin)) return false;
    const PluginDescriptor* base = base_for(current, plugin);
    if (plugin.wraps_base && (!base || !base->base_technique)) return false;
    return wire_inputs(config, pass, plugin, base).has_value();
  });
}

std::vector<const PluginDescriptor*> compatible_bases(const PipelineConfig& config, int pass,
                                                      const PluginRegistry& plugins) {
  const PassConfig& wrapper = config.passes[pass];
  return matching(plugins, [&](const PluginDescriptor& base) {
    return base.base_technique && produces_ao(base) && wire_inputs(config, pass, *wrapper.descriptor, &base);
  });
}

PipelineConfig with_technique(const PipelineConfig& config, int pass, const PluginDescriptor& plugin,
                              const PluginRegistry& plugins) {
  PipelineConfig edited = config;
  PassConfig& target = edited.passes[pass];
  const PassConfig& old = config.passes[pass];
  const PluginDescriptor* base = base_for(old, plugin);
  target.inputs = wire_inputs(config, pass, plugin, base).value();
  if (plugin.wraps_base) {
    const ParamValues& base_params = old.base ? old.base->params : old.params;
    target.base = BaseConfig{base->id, carried_params(base_params, *base), old.location};
    target.params = carried_params(old.params, plugin);
  } else {
    target.params = carried_params(old.base ? old.base->params : old.params, plugin);
    target.base.reset();
  }
  if (!plugin.foveated_count) target.foveation.reset();  // a technique with no tap count to lower
  target.plugin = plugin.id;
  target.descriptor = plugins.find(plugin.id);
  check_wiring(edited);
  return edited;
}

PipelineConfig with_base(const PipelineConfig& config, int pass, const PluginDescriptor& base) {
  PipelineConfig edited = config;
  PassConfig& wrapper = edited.passes[pass];
  wrapper.inputs = wire_inputs(config, pass, *wrapper.descriptor, &base).value();
  wrapper.base = BaseConfig{base.id, carried_params(config.passes[pass].base->params, base), wrapper.location};
  check_wiring(edited);
  return edited;
}

}  // namespace aolab
