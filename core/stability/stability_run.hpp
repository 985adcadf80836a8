// One technique through every stability measure: jitter and orbit at the user's view, then every
// failure case at its own.
#pragma once

#include "plugin/plugin_registry.hpp"
#include "stability/stability_cases.hpp"

#include <functional>
#include <string>
#include <vector>

namespace aolab {

struct CaseResult {
  std::string name;
  std::vector<CaseOutcome> runs;
};

struct TechniqueStability {
  std::string config;
  std::string plugin;  // "temporal+gtao": ao_plugins
  SequenceResult jitter;
  SequenceResult orbit;
  std::vector<CaseResult> cases;
};

// The technique's config with `overrides` applied after the user's (throws ConfigError).
using ConfigLoader = std::function<PipelineConfig(const std::vector<std::string>& overrides)>;

// Needs a current GL context.
TechniqueStability measure_stability(const PluginRegistry& plugins, const ConfigLoader& load,
                                     const StabilitySettings& settings, const std::vector<float>& radii,
                                     const StepDone& step = {});

// The steps measure_stability reports for one technique.
int stability_steps(const PipelineConfig& technique, const StabilitySettings& settings, const std::vector<float>& radii);

// "temporal+gtao": the plugins of the passes whose AO the measures describe, last first: the
// technique passes (is_technique_pass) and those that accumulate frames over them. A filter (the
// blur) is neither: it changes the measures but is no part of the technique's name.
std::string ao_plugins(const PipelineConfig& config);

}  // namespace aolab
