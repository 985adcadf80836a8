#include "bench/sweep_check.hpp"

#include "pipeline/config_overrides.hpp"

namespace aolab {
namespace {

PipelineConfig check(const Combination& combination, const PluginRegistry& plugins,
                     std::span<const std::string> scene_names) {
  std::vector<std::string> overrides;
  for (const SweepOverride& change : combination.overrides) overrides.push_back(change.text());
  try {
    return load_pipeline(combination.config, overrides, plugins, scene_names);
  } catch (const ConfigError& error) {
    for (const SweepOverride& change : combination.overrides)
      if (error.location().origin == override_origin(change.text()))
        throw ConfigError(change.location, "technique '" + combination.technique + "': " + error.message());
    throw;
  }
}

}  // namespace

std::vector<PipelineConfig> check_combinations(std::span<const Combination> combinations, const PluginRegistry& plugins,
                                               std::span<const std::string> scene_names) {
  std::vector<PipelineConfig> configs;
  for (const Combination& combination : combinations) configs.push_back(check(combination, plugins, scene_names));
  return configs;
}

}  // namespace aolab
