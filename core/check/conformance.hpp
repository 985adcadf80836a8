// The conformance suite `aolab check` runs on a technique: what every AO estimator must do, checked
// on the smallest scenes that show it, each check reported with the value it measured.
#pragma once

#include "pipeline/pipeline_run.hpp"
#include "plugin/plugin_registry.hpp"

#include <aolab/plugin.hpp>
#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace aolab {

struct CheckResult {
  std::string name;      // what is checked, e.g. "contact crease darkens"
  bool passed = false;
  std::string measured;  // the value and the bound, e.g. "0.412 < 0.8"
};

// The pixel `world` projects to in `run`'s output (rows bottom to top, as images are read back).
glm::ivec2 pixel_of(const PipelineRun& run, glm::vec3 world);

// The mean over the 5x5 window around `centre`: single pixels carry a per-pixel rotation's noise.
float window_mean(const Image& image, glm::ivec2 centre);

// Runs every check on `plugin` (any plugin whose first output is visibility, its inputs taken from
// the G-buffer's outputs of the same names, its `radius` set to 1 m where it has one) on the
// current GL context, at 96x64: a flat plane stays unoccluded from above and obliquely, a contact crease
// darkens while open floor stays bright, darkening grows with the declared intensity parameter,
// values stay in [0, 1] and finite with 1 on sky, every parameter reaches a shader (u_<id>) or the
// plugin's code and every u_* uniform is set (UniformAudit), and a base technique does the same
// under `mssao`.
std::vector<CheckResult> check_technique(const PluginRegistry& plugins, const PluginDescriptor& plugin);

}  // namespace aolab
