// Every combination validated through load_pipeline before anything renders, so a parameter the
// technique does not have, or a value out of its range, fails at once, located in the sweep file.
#pragma once

#include "bench/combination.hpp"
#include "pipeline/pipeline_config.hpp"

#include <span>
#include <string>
#include <vector>

namespace aolab {

// One validated config per combination, in the same order. Throws ConfigError: an error that
// comes from an override is located where the sweep file gives that value.
std::vector<PipelineConfig> check_combinations(std::span<const Combination> combinations, const PluginRegistry& plugins,
                                               std::span<const std::string> scene_names);

}  // namespace aolab
