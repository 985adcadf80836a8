// A plugin descriptor's parameters and slots as spans, and lookups in them by name and by role.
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

// The first parameter of `role` (a plugin declares at most one radius), or null.
inline const ParamInfo* find_role(const PluginDescriptor& plugin, ParamRole role) {
  for (const ParamInfo& param : params_of(plugin))
    if (param.role == role) return &param;
  return nullptr;
}

inline std::vector<const ParamInfo*> params_with_role(const PluginDescriptor& plugin, ParamRole role) {
  std::vector<const ParamInfo*> found;
  for (const ParamInfo& param : params_of(plugin))
    if (param.role == role) found.push_back(&param);
  return found;
}

inline const char* role_name(ParamRole role) {
  switch (role) {
    case ParamRole::Quality: return "quality";
    case ParamRole::Radius: return "radius";
    case ParamRole::Intensity: return "intensity";
    case ParamRole::Cost: return "cost";
  }
  return "?";
}

}  // namespace aolab
