#include "check/conformance.hpp"

#include "io/private_folder.hpp"
#include "pipeline/descriptor_lookup.hpp"
#include "scene/builtin_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

namespace aolab {

namespace {

namespace fs = std::filesystem;

const std::string kTopDown = "{eye: [0, 6, 0], target: [0, 0, 0], up: [0, 0, -1], fov_y_deg: 60}";
const std::string kOblique = "{eye: [0, 3, 8], target: [0, 0, 2], fov_y_deg: 60}";
const std::string kBoxView = "{eye: [0, 2.5, 4], target: [0, 0.3, 0], fov_y_deg: 50}";
const std::string kWithSky = "{eye: [5.5, 1.5, 6.5], target: [0, 1.5, 0], fov_y_deg: 60}";
const glm::vec3 kCrease{0.0f, 0.02f, 0.53f};     // the unit box's front face is at z = 0.5
const glm::vec3 kOpenFloor{0.0f, 0.0f, 2.2f};    // 1.7 m from it
const glm::vec3 kNearCrease{0.0f, 0.02f, 0.55f};  // where a 5x5 window still sees the crease
constexpr double kCheckRadius = 1.0;               // metres

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

const std::string kGbufferSlots[] = {"depth", "normal", "albedo", "color"};

// The technique's pass: `plugin` itself, or `wrapper` running it as its base. Empty when the
// technique reads an input the G-buffer does not make.
std::optional<std::string> ao_pass(const PluginDescriptor& plugin, const PluginDescriptor* wrapper) {
  std::string inputs;
  for (std::uint32_t i = 0; i < plugin.input_count; ++i) {
    const std::string slot = plugin.inputs[i].name;
    if (std::find(std::begin(kGbufferSlots), std::end(kGbufferSlots), slot) == std::end(kGbufferSlots)) {
      if (!plugin.inputs[i].optional) return std::nullopt;
      continue;
    }
    inputs += (inputs.empty() ? "" : ", ") + slot + ": gbuffer." + slot;
  }
  std::string params;
  if (const ParamInfo* radius = find_role(plugin, ParamRole::Radius))
    params = "params: {" + std::string(radius->id) + ": " + std::to_string(kCheckRadius) + "}";
  const std::string technique = "plugin: " + std::string(plugin.id) + (params.empty() ? "" : ", " + params);
  const std::string pass = wrapper ? "plugin: " + std::string(wrapper->id) + ", base: {" + technique + "}" : technique;
  return "{name: ao, " + pass + ", inputs: {" + inputs + "}}";
}

std::string pipeline(const std::string& ao, const std::string& scene, const std::string& camera) {
  return "output: {width: 96, height: 64}\nscene: " + scene + "\ncamera: " + camera +
         "\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n  - " + ao + "\n";
}

// Runs the pipelines of one technique, each rendered once.
class TechniqueRuns {
 public:
  TechniqueRuns(const PluginRegistry& plugins, std::string ao)
      : plugins_(plugins), ao_(std::move(ao)),
        file_(private_folder() / "check.yaml") {}
  ~TechniqueRuns() {
    std::error_code ignored;
    fs::remove(file_, ignored);
  }
  TechniqueRuns(const TechniqueRuns&) = delete;
  TechniqueRuns& operator=(const TechniqueRuns&) = delete;

  std::unique_ptr<PipelineRun> render(const std::string& scene, const std::string& camera,
                                      const std::vector<std::string>& overrides = {}) const {
    std::ofstream(file_) << pipeline(ao_, scene, camera);
    auto run = std::make_unique<PipelineRun>(plugins_, load_pipeline(file_, overrides, plugins_, builtin_scene_names()));
    run->render(1);
    return run;
  }

 private:
  const PluginRegistry& plugins_;
  std::string ao_;
  fs::path file_;
};

std::string first_output(const PluginDescriptor& plugin) { return plugin.output_count ? plugin.outputs[0].name : ""; }

float minimum(const Image& image) {
  float lowest = 1.0f;
  for (float value : image.pixels) lowest = std::min(lowest, value);
  return lowest;
}

void check_plane(const TechniqueRuns& runs, const std::string& slot, const std::string& view_name,
                 const std::string& camera, std::vector<CheckResult>& results) {
  const float lowest = minimum(runs.render("plane", camera)->read("ao", slot));
  results.push_back({"flat plane stays unoccluded " + view_name, lowest >= 0.98f, format("min %.3f >= 0.98", lowest)});
}

void check_crease(const TechniqueRuns& runs, const std::string& slot, const std::string& prefix,
                  std::vector<CheckResult>& results) {
  const auto run = runs.render("box", kBoxView);
  const std::vector<std::string>& warnings = run->renderer().warnings();
  results.push_back({prefix + "parameters and uniforms connected", warnings.empty(),
                     warnings.empty() ? "every parameter reaches a shader or the code, every u_* is set"
                                      : std::to_string(warnings.size()) + " problem(s), first: " + warnings.front()});
  const Image ao = run->read("ao", slot);
  const glm::ivec2 crease = pixel_of(*run, kCrease);
  const glm::ivec2 floor = pixel_of(*run, kOpenFloor);
  const float at_crease = window_mean(ao, crease);  // one slice or kernel per pixel may run along it
  const float at_floor = ao.at(floor.x, floor.y);
  results.push_back({prefix + "contact crease darkens", at_crease < 0.8f, format("5x5 mean %.3f < 0.8", at_crease)});
  results.push_back({prefix + "open floor stays bright", at_floor > 0.95f, format("%.3f > 0.95", at_floor)});
}

void check_intensity(const TechniqueRuns& runs, const ParamInfo& info, const std::string& slot,
                     std::vector<CheckResult>& results) {
  const std::string id = info.id;
  const double top = info.default_value > 0 ? info.default_value : info.max;
  std::vector<double> values;
  std::vector<float> crease;
  for (double fraction : {0.1, 0.3, 0.6}) {
    values.push_back(std::clamp(top * fraction, info.min, info.max));
    const auto run = runs.render("box", kBoxView, {"ao." + id + "=" + std::to_string(values.back())});
    crease.push_back(window_mean(run->read("ao", slot), pixel_of(*run, kNearCrease)));
  }
  const bool monotone = crease[0] > crease[1] + 0.02f && crease[1] > crease[2] + 0.02f;
  results.push_back({"darker as " + id + " grows", monotone,
                     "crease " + format("%.3f, %.3f, %.3f", crease[0], crease[1], crease[2]) + " at " + id + " " +
                         format("%g, %g, %g", values[0], values[1], values[2]) + " (each step > 0.02)"});
}

void check_range(const TechniqueRuns& runs, const std::string& slot, const std::string& prefix,
                 std::vector<CheckResult>& results) {
  const Image ao = runs.render("default", kWithSky)->read("ao", slot);
  int non_finite = 0;
  float lowest = 1.0f, highest = 0.0f;
  for (float value : ao.pixels) {
    if (!std::isfinite(value)) {
      ++non_finite;
      continue;
    }
    lowest = std::min(lowest, value);
    highest = std::max(highest, value);
  }
  const float sky = ao.at(ao.width / 2, ao.height - 1);
  results.push_back({prefix + "no NaN or Inf", non_finite == 0, format("%.0f of %.0f pixels", non_finite,
                                                                        static_cast<double>(ao.pixels.size()))});
  results.push_back({prefix + "values in [0, 1]", lowest >= 0.0f && highest <= 1.0f,
                     format("min %.3f, max %.3f", lowest, highest)});
  results.push_back({prefix + "1 on sky", sky == 1.0f, format("%.4f == 1", sky)});
}

}  // namespace

float window_mean(const Image& image, glm::ivec2 centre) {
  float sum = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) sum += image.at(centre.x + dx, centre.y + dy);
  return sum / 25.0f;
}

glm::ivec2 pixel_of(const PipelineRun& run, glm::vec3 world) {
  const Camera& camera = run.renderer().camera();
  const glm::vec4 clip = camera.projection * camera.view * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  const glm::vec2 size(run.config().width, run.config().height);
  return glm::ivec2((ndc * 0.5f + 0.5f) * size);
}

std::vector<CheckResult> check_technique(const PluginRegistry& plugins, const PluginDescriptor& plugin) {
  const std::string slot = first_output(plugin);
  const std::optional<std::string> ao = ao_pass(plugin, nullptr);
  if (slot.empty() || !ao)
    return {{"runs on the G-buffer", false, "needs an output and only inputs named like G-buffer outputs (depth, normal, albedo, color)"}};
  std::vector<CheckResult> results;
  const TechniqueRuns runs(plugins, *ao);
  check_plane(runs, slot, "from above", kTopDown, results);
  check_plane(runs, slot, "obliquely", kOblique, results);
  check_crease(runs, slot, "", results);
  for (const ParamInfo* intensity : params_with_role(plugin, ParamRole::Intensity))
    check_intensity(runs, *intensity, slot, results);
  check_range(runs, slot, "", results);
  const PluginDescriptor* mssao = plugins.find("mssao");
  if (plugin.base_technique && mssao) {
    const TechniqueRuns wrapped(plugins, *ao_pass(plugin, mssao));
    check_crease(wrapped, first_output(*mssao), "as mssao's base: ", results);
    check_range(wrapped, first_output(*mssao), "as mssao's base: ", results);
  }
  return results;
}

}  // namespace aolab
