#include "stability/stability_cases.hpp"

#include "gl/readback.hpp"
#include "io/config_values.hpp"
#include "metrics/error_stats.hpp"
#include "metrics/regions.hpp"
#include "pipeline/descriptor_lookup.hpp"
#include "reference/pixel_geometry.hpp"
#include "reference/run_reference.hpp"
#include "stability/banding.hpp"
#include "stability/failure_regions.hpp"

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace aolab {
namespace {

constexpr float kBorderFraction = 0.05f;
constexpr float kGrazingDistance = 4.0f;
constexpr float kGrazingElevationsDeg[] = {5, 15, 30};

std::vector<std::string> at_view(const std::string& scene, const std::string& view) {
  return {"scene=" + scene, "camera={view: " + view + "}"};
}

// As at_view, rendering a tenth of the width and height beyond each side (docs/guard-band.md).
std::vector<std::string> with_guard_band(const std::string& scene, const std::string& view) {
  std::vector<std::string> overrides = at_view(scene, view);
  overrides.push_back("output.guard_band=0.1");
  return overrides;
}

// The frame and its reference, as the sequence measures trace it.
FrameImages frame_with_reference(PipelineRun& run, const StabilitySettings& settings) {
  run.render(1);
  const ReferenceSettings reference{settings.rays, ao_radius(run.config()).value_or(1.0f), Falloff::None};
  return {final_ao(run), reference_for_run(run, reference, settings.cache_dir).visibility};
}

// The truth of a lone floor: 1 wherever it shows, kNoGeometry on sky.
Image floor_truth(const PipelineRun& run, const Image& depth) {
  Image truth = depth;
  for (float& value : truth.pixels) value = is_sky(value, run.renderer().camera()) ? kNoGeometry : 1.0f;
  return truth;
}

// The G-buffer depth of the frame, as the reference reads it.
Image gbuffer_depth(const PipelineRun& run) { return reference_request(run, {}, {}).depth; }

// Signed error and RMSE of the AO over `mask` (and the reference's geometry).
Numbers error_numbers(const FrameImages& images, const Image& mask) {
  double sum = 0, squares = 0;
  std::size_t pixels = 0;
  for (std::size_t i = 0; i < mask.pixels.size(); ++i) {
    const float reference = images.reference.pixels[i];
    if (mask.pixels[i] == 0.0f || reference == kNoGeometry) continue;
    const double error = usable_estimate(reference, images.ao.pixels[i]) - reference;
    sum += error;
    squares += error * error;
    ++pixels;
  }
  const double n = static_cast<double>(pixels);
  return {{"bias", pixels ? sum / n : NAN}, {"rmse", pixels ? std::sqrt(squares / n) : NAN}, {"pixels", n}};
}

StabilityCase halo_case() {
  return {"halo",
          {{"edge", at_view("edge", "reveal")}, {"forge", at_view("forge", "front")}},
          [](PipelineRun& run, const StabilitySettings& settings, FrameImages& images, const StepDone&) {
            images = frame_with_reference(run, settings);
            return error_numbers(images, far_side_band(gbuffer_depth(run), run.renderer().camera()));
          }};
}

StabilityCase screen_edge_case() {
  return {"screen_edge",
          {{"edge", at_view("edge", "main")},
           {"forge", at_view("forge", "front")},
           {"edge_guard_band", with_guard_band("edge", "main")},
           {"forge_guard_band", with_guard_band("forge", "front")}},
          [](PipelineRun& run, const StabilitySettings& settings, FrameImages& images, const StepDone&) {
            images = frame_with_reference(run, settings);
            return error_numbers(images, border_band(geometry_mask(images.reference), kBorderFraction));
          }};
}

// The error over the thin parts in one frame, and their flicker along the orbit.
Numbers measure_thin_parts(PipelineRun& run, const StabilitySettings& settings, FrameImages& images,
                           const StepDone& step) {
  images = frame_with_reference(run, settings);
  Numbers numbers = error_numbers(images, thin_parts(gbuffer_depth(run), run.renderer().camera()));
  const RegionOf thin = [](const Image& depth, const Camera& camera) { return thin_parts(depth, camera); };
  const Numbers orbit = flicker_numbers(measure_orbit(run, settings, step, thin).flicker, "orbit.");
  numbers.insert(numbers.end(), orbit.begin(), orbit.end());
  return numbers;
}

StabilityCase thin_case() {
  StabilityCase thin{"thin", {{"front", at_view("thin", "front")}}, measure_thin_parts};
  thin.orbits = true;
  return thin;
}

// Thin occluders a little in front of a surface: the error over what lies behind them, where a
// depth buffer shows the occluders but not the open gap behind them.
StabilityCase thin_occluder_case() {
  return {"thin_occluder",
          {{"poles", at_view("poles", "front")}},
          [](PipelineRun& run, const StabilitySettings& settings, FrameImages& images, const StepDone&) {
            images = frame_with_reference(run, settings);
            return error_numbers(images, behind_thin_parts(gbuffer_depth(run), run.renderer().camera()));
          }};
}

// The floor seen from `degrees` above it, looking at the origin: visibility is 1 everywhere.
CaseRun grazing_run(float degrees) {
  const float height = kGrazingDistance * std::sin(glm::radians(degrees));
  const float back = kGrazingDistance * std::cos(glm::radians(degrees));
  return {format_number(degrees) + "deg",
          {"scene=plane", "camera={eye: [0, " + format_number(height) + ", " + format_number(back) +
                              "], target: [0, 0, 0], fov_y_deg: 50}"}};
}

StabilityCase grazing_floor_case() {
  StabilityCase grazing{"grazing_floor", {}, [](PipelineRun& run, const StabilitySettings&, FrameImages& images, const StepDone&) {
    run.render(1);
    images = {final_ao(run), floor_truth(run, gbuffer_depth(run))};
    double sum = 0, lowest = std::numeric_limits<double>::infinity();
    std::size_t pixels = 0;
    for (std::size_t i = 0; i < images.ao.pixels.size(); ++i) {
      if (images.reference.pixels[i] == kNoGeometry) continue;
      const double value = usable_estimate(1.0f, images.ao.pixels[i]);
      sum += value;
      lowest = std::min(lowest, value);
      ++pixels;
    }
    return Numbers{{"mean", pixels ? sum / static_cast<double>(pixels) : NAN}, {"min", pixels ? lowest : NAN},
                   {"pixels", static_cast<double>(pixels)}};
  }};
  for (float degrees : kGrazingElevationsDeg) grazing.runs.push_back(grazing_run(degrees));
  return grazing;
}

// The override key of the technique's AO radius ("ao.radius", "ao.base.radius") and its range.
struct RadiusParam {
  std::string key;
  const ParamInfo* info = nullptr;
};

std::optional<RadiusParam> radius_param(const PipelineConfig& config) {
  const auto info_of = [](const ParamValues& params) -> const ParamInfo* {
    return params.plugin ? find_role(*params.plugin, ParamRole::Radius) : nullptr;
  };
  for (const PassConfig& pass : config.passes) {
    if (const ParamInfo* info = info_of(pass.params)) return RadiusParam{pass.name + "." + info->id, info};
    if (pass.base)
      if (const ParamInfo* info = info_of(pass.base->params)) return RadiusParam{pass.name + ".base." + info->id, info};
  }
  return std::nullopt;
}

StabilityCase radius_case(const PipelineConfig& technique, const std::vector<float>& radii) {
  StabilityCase radius{"radius", {}, [](PipelineRun& run, const StabilitySettings& settings, FrameImages& images, const StepDone&) {
    images = frame_with_reference(run, settings);
    return error_numbers(images, geometry_mask(images.reference));
  }};
  if (const std::optional<RadiusParam> param = radius_param(technique))
    for (float r : radii)
      if (r >= param->info->min && r <= param->info->max) {
        std::vector<std::string> overrides = at_view("forge", "front");
        overrides.push_back(param->key + "=" + format_number(r));
        radius.runs.push_back({format_number(r), overrides});
      }
  return radius;
}

StabilityCase banding_case() {
  return {"banding",
          {{"plane", at_view("plane", "oblique")}},
          [](PipelineRun& run, const StabilitySettings& settings, FrameImages& images, const StepDone&) {
            images = frame_with_reference(run, settings);
            const Image geometry = geometry_mask(images.reference);
            Image error = images.ao;
            for (std::size_t i = 0; i < error.pixels.size(); ++i) error.pixels[i] -= images.reference.pixels[i];
            const Banding ao = row_banding(error, geometry), truth = row_banding(images.reference, geometry);
            return Numbers{{"peak_amplitude", ao.peak_amplitude},
                           {"peak_period_rows", ao.peak_period_rows},
                           {"reference_peak_amplitude", truth.peak_amplitude},
                           {"rows", static_cast<double>(ao.rows)}};
          }};
}

StabilityCase sky_case() {
  return {"sky",
          {{"plane", at_view("plane", "oblique")}},
          [](PipelineRun& run, const StabilitySettings&, FrameImages& images, const StepDone&) {
            run.render(1);
            double nonfinite = 0;
            for (const Renderer::Output& output : run.renderer().outputs())
              for (float value : read_texture(output.texture).pixels) nonfinite += !std::isfinite(value);
            images = {final_ao(run), floor_truth(run, gbuffer_depth(run))};
            double sky = 0, not_one = 0;
            for (std::size_t i = 0; i < images.ao.pixels.size(); ++i) {
              if (images.reference.pixels[i] != kNoGeometry) continue;
              ++sky;
              not_one += images.ao.pixels[i] != 1.0f;
            }
            return Numbers{{"nonfinite", nonfinite}, {"sky_pixels", sky}, {"sky_not_one", not_one}};
          }};
}

}  // namespace

Numbers flicker_numbers(const Flicker& flicker, const std::string& prefix) {
  return {{prefix + "flicker", flicker.flicker},
          {prefix + "reference_flicker", flicker.reference_flicker},
          {prefix + "ratio", flicker.ratio},
          {prefix + "error_flicker", flicker.error_flicker},
          {prefix + "calm_flicker", flicker.calm_flicker},
          {prefix + "pixels", static_cast<double>(flicker.pixels)},
          {prefix + "calm_pixels", static_cast<double>(flicker.calm_pixels)}};
}

std::vector<StabilityCase> stability_cases(const PipelineConfig& technique, const std::vector<float>& radii) {
  return {halo_case(),          screen_edge_case(), thin_case(),    thin_occluder_case(), grazing_floor_case(),
          radius_case(technique, radii), banding_case(), sky_case()};
}

int case_steps(const StabilityCase& stability_case, const StabilitySettings& settings) {
  const int per_run = stability_case.orbits ? 1 + settings.frames : 1;
  return per_run * static_cast<int>(stability_case.runs.size());
}

}  // namespace aolab
