#include "stability/stability_run.hpp"

#include "pipeline/technique_pass.hpp"

namespace aolab {

std::string ao_plugins(const PipelineConfig& config) {
  std::string names;
  for (const PassConfig& pass : config.passes)
    if (is_technique_pass(pass) || pass.descriptor->accumulates_frames)
      names = names.empty() ? pass.plugin : pass.plugin + "+" + names;
  return names;
}

TechniqueStability measure_stability(const PluginRegistry& plugins, const ConfigLoader& load,
                                     const StabilitySettings& settings, const std::vector<float>& radii,
                                     const StepDone& step) {
  const PipelineConfig technique = load({});
  TechniqueStability result{technique.file.string(), ao_plugins(technique), {}, {}, {}};
  PipelineRun run(plugins, technique);
  result.jitter = measure_jitter(run, settings, step);
  result.orbit = measure_orbit(run, settings, step);
  for (const StabilityCase& stability_case : stability_cases(technique, radii)) {
    CaseResult& measured = result.cases.emplace_back(CaseResult{stability_case.name, {}});
    for (const CaseRun& case_run : stability_case.runs) {
      run.reconfigure(plugins, load(case_run.overrides));  // keeps the programs: a case changes no shader
      CaseOutcome outcome{case_run.name, {}, {}};
      outcome.numbers = stability_case.measure(run, settings, outcome.images, step);
      measured.runs.push_back(std::move(outcome));
      if (step) step();
    }
  }
  return result;
}

int stability_steps(const PipelineConfig& technique, const StabilitySettings& settings, const std::vector<float>& radii) {
  int steps = 2 * settings.frames;
  for (const StabilityCase& stability_case : stability_cases(technique, radii))
    steps += case_steps(stability_case, settings);
  return steps;
}

}  // namespace aolab
