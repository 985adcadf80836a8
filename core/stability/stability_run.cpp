#include "stability/stability_run.hpp"

namespace aolab {

std::string ao_plugins(const PipelineConfig& config) {
  std::string names;
  for (const PassConfig& pass : config.passes) {
    if (pass.plugin == "blur" || pass.descriptor == nullptr) continue;
    bool computes_ao = false;
    for (std::uint32_t i = 0; i < pass.descriptor->output_count; ++i)
      computes_ao |= std::string_view(pass.descriptor->outputs[i].name) == "ao";
    if (computes_ao) names = names.empty() ? pass.plugin : pass.plugin + "+" + names;
  }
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
