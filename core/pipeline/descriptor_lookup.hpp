// A plugin descriptor's parameters and slots as spans, and lookups in them by name.
#pragma once

#include <aolab/plugin.hpp>

#include <span>
#include <string_view>
#include <vector>

namespace aolab {

inline std::span<const ParamInfo> params_of(const PluginDescriptor& plugin) {
  return {plugin.params, plugin.param_count};
}
inline std::span<const SlotInfo> inputs_of(const PluginDescriptor& plugin) {
  return {plugin.inputs, plugin.input_count};
}
inline std::span<const SlotInfo> outputs_of(const PluginDescriptor& plugin) {
  return {plugin.outputs, plugin.output_count};
}

inline const SlotInfo* find_slot(std::span<const SlotInfo> slots, std::string_view name) {
  for (const SlotInfo& slot : slots)
    if (slot.name == name) return &slot;
  return nullptr;
}

inline std::vector<std::string_view> slot_names(std::span<const SlotInfo> slots) {
  std::vector<std::string_view> names;
  for (const SlotInfo& slot : slots) names.emplace_back(slot.name);
  return names;
}

inline std::vector<std::string_view> param_ids(const PluginDescriptor& plugin) {
  std::vector<std::string_view> ids;
  for (const ParamInfo& param : params_of(plugin)) ids.emplace_back(param.id);
  return ids;
}

}  // namespace aolab
