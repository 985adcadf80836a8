// A validated pipeline carried over to a registry whose plugins were reloaded: every pass and base
// points at its plugin's new declaration and keeps the values of the parameters that still exist.
#pragma once

#include "pipeline/pipeline_config.hpp"
#include "plugin/plugin_registry.hpp"

namespace aolab {

// A parameter keeps its value where the new declaration has one of the same id and type (clamped
// into the new range); the others take the new defaults. Throws ConfigError when the config's
// inputs no longer fit the new declarations.
PipelineConfig rebind_plugins(PipelineConfig config, const PluginRegistry& plugins);

}  // namespace aolab
