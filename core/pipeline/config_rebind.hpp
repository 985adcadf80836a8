// A validated pipeline carried over to a registry whose plugins were reloaded: every pass and base
// points at its plugin's new declaration and keeps the values of the parameters that still exist.
#pragma once

#include "pipeline/pipeline_config.hpp"
#include "plugin/plugin_registry.hpp"

namespace aolab {

// `plugin`'s defaults, with each value of `old` whose parameter `plugin` declares with the same id
// and type, clamped into the new range: how a pass keeps its values when its plugin is reloaded or
// replaced by another.
ParamValues carried_params(const ParamValues& old, const PluginDescriptor& plugin);

// A parameter keeps its value where the new declaration has one of the same id and type (clamped
// into the new range); the others take the new defaults. Throws ConfigError when the config's
// inputs no longer fit the new declarations.
PipelineConfig rebind_plugins(PipelineConfig config, const PluginRegistry& plugins);

}  // namespace aolab
