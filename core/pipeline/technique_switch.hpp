// Swapping the technique of one pass of a pipeline, as the viewer's technique combos do: which
// plugins can take the pass's place (their inputs can be wired from the passes before it), and the
// edited pipeline, with the parameters whose ids match carried over.
#pragma once

#include <vector>

#include "pipeline/pipeline_config.hpp"
#include "plugin/plugin_registry.hpp"

namespace aolab {

// The techniques that can run as pass `pass` (the current one included), sorted by id.
std::vector<const PluginDescriptor*> compatible_techniques(const PipelineConfig& config, int pass,
                                                           const PluginRegistry& plugins);
// The base techniques the wrapper at `pass` can run.
std::vector<const PluginDescriptor*> compatible_bases(const PipelineConfig& config, int pass,
                                                      const PluginRegistry& plugins);

// `config` with pass `pass` running `plugin`, keeping the parameters whose ids match (see
// carried_params). A wrapper replacing a base technique runs the old technique as its base; a
// base technique replacing a wrapper takes the values of the wrapper's base. Throws ConfigError
// if the result is not wired as the validator requires.
PipelineConfig with_technique(const PipelineConfig& config, int pass, const PluginDescriptor& plugin,
                              const PluginRegistry& plugins);
PipelineConfig with_base(const PipelineConfig& config, int pass, const PluginDescriptor& base);

}  // namespace aolab
