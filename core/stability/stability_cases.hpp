// The failure cases of `aolab stability`: each a name, the runs it makes of a technique (each run
// a list of config overrides, applied after the user's), and what it measures in them.
#pragma once

#include "pipeline/pipeline_config.hpp"
#include "stability/sequence_measures.hpp"

#include <string>
#include <utility>
#include <vector>

namespace aolab {

using Numbers = std::vector<std::pair<std::string, double>>;

struct CaseRun {
  std::string name;                    // "edge", "5deg", "1" (a radius)
  std::vector<std::string> overrides;  // "scene=edge", "camera={view: main}"
};

struct CaseOutcome {
  std::string run;
  Numbers numbers;
  FrameImages images;
};

struct StabilityCase {
  std::string name;  // "halo", "screen_edge", ...
  std::vector<CaseRun> runs;
  std::function<Numbers(PipelineRun& run, const StabilitySettings& settings, FrameImages& images, const StepDone& step)>
      measure;
  bool orbits = false;  // the measure also follows the camera orbit: one more step per frame of it
};

// A flicker measure's numbers: "flicker", "reference_flicker", "ratio", ..., each after `prefix`.
Numbers flicker_numbers(const Flicker& flicker, const std::string& prefix = "");

// The radii of the radius case, in metres.
inline const std::vector<float> kDefaultCaseRadii{0.1f, 0.3f, 1, 3, 10, 30, 100};

// Every case for `technique` (its config as the user's overrides leave it): radii beyond its AO
// parameter's declared range are left out of the radius case.
std::vector<StabilityCase> stability_cases(const PipelineConfig& technique, const std::vector<float>& radii);

// The frames a case's measure counts as steps of progress.
int case_steps(const StabilityCase& stability_case, const StabilitySettings& settings);

}  // namespace aolab
