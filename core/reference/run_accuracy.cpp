#include "reference/run_accuracy.hpp"

#include "io/config_values.hpp"
#include "metrics/metric_table.hpp"
#include "metrics/metrics_json.hpp"

#include <cmath>
#include <cstdio>

namespace aolab {

namespace {

std::string thickness_name(float thickness) {
  return std::isinf(thickness) ? "infinite" : format_number(thickness) + " m";
}

const InputBinding* color_input(const PassConfig& pass) {
  for (const InputBinding& input : pass.inputs)
    if (input.slot == "color") return &input;
  return nullptr;
}

// What the blend pass's multiply mode makes of `color` with the reference as its AO.
Image darkened_by(Image color, const Image& visibility) {
  for (int y = 0; y < color.height; ++y)
    for (int x = 0; x < color.width; ++x) {
      const float value = visibility.at(x, y);
      if (value == kNoGeometry) continue;
      for (int channel = 0; channel < 3; ++channel) color.at(x, y, channel) *= value;
    }
  return color;
}

}  // namespace

RunAccuracy measure_accuracy(const PipelineRun& run, const RunReference& reference, const RunReference* limit) {
  RunAccuracy accuracy{reference.settings, reference.from_cache, {}, {}, {}, {}};
  const Image geometry = geometry_mask(reference.visibility);
  for (const AoImage& image : ao_images(run)) {
    AoAccuracy& measured = accuracy.images.emplace_back(
        AoAccuracy{image.pass, image.slot, compare_ao(reference.visibility, image.visibility, geometry, &reference.depth), {}});
    if (limit) measured.against_limit = compare_ao(limit->visibility, image.visibility, geometry, &reference.depth);
  }
  if (limit)
    accuracy.limit = LimitAccuracy{limit->settings, limit->from_cache,
                                   compare_ao(reference.visibility, limit->visibility, geometry, &reference.depth)};

  const PassConfig& final_pass = run.config().passes.back();
  if (const InputBinding* color = color_input(final_pass)) {
    const Image final_image = run.read(final_pass.name, final_pass.descriptor->outputs[0].name);
    const Image without_ao = run.read(color->pass, color->output);
    accuracy.final_vs_no_ao = different_pixels(final_image, without_ao);
    accuracy.final_vs_reference = different_pixels(final_image, darkened_by(without_ao, reference.visibility));
  }
  return accuracy;
}

Json accuracy_json(const RunAccuracy& accuracy) {
  Json json = {{"reference_rays", accuracy.settings.rays},
               {"reference_radius_m", accuracy.settings.radius},
               {"reference_falloff", falloff_name(accuracy.settings.falloff)},
               {"reference_from_cache", accuracy.reference_from_cache},
               {"ao", Json::array()}};
  for (const AoAccuracy& image : accuracy.images) {
    Json& measured = json["ao"].emplace_back(
        Json{{"pass", image.pass}, {"slot", image.slot}, {"error", comparison_json(image.comparison)}});
    if (image.against_limit) measured["error_vs_limit"] = comparison_json(*image.against_limit);
  }
  if (accuracy.limit) {
    const ReferenceSettings& limit = accuracy.limit->settings;
    Json& described = json["screen_space_limit"] = {{"thickness", thickness_name(limit.thickness)},
                                                    {"march_step_px", limit.march_step_px},
                                                    {"layers", limit.layers},
                                                    {"from_cache", accuracy.limit->from_cache},
                                                    {"error_vs_reference", comparison_json(accuracy.limit->comparison)}};
    if (limit.layers == 2) described["min_separation_m"] = limit.min_separation;
  }
  if (accuracy.final_vs_no_ao) json["final_vs_no_ao"] = different_pixels_json(*accuracy.final_vs_no_ao);
  if (accuracy.final_vs_reference) json["final_vs_reference"] = different_pixels_json(*accuracy.final_vs_reference);
  return json;
}

void print_accuracy_table(std::ostream& out, const RunAccuracy& accuracy) {
  char line[200];
  std::snprintf(line, sizeof line, "accuracy against the reference (%d rays of %g m, falloff %s%s):\n",
                accuracy.settings.rays, static_cast<double>(accuracy.settings.radius),
                std::string(falloff_name(accuracy.settings.falloff)).c_str(),
                accuracy.reference_from_cache ? ", cached" : "");
  out << line;
  if (accuracy.limit) {
    const ReferenceSettings& limit = accuracy.limit->settings;
    char separation[64] = "";
    if (limit.layers == 2)
      std::snprintf(separation, sizeof separation, ", second %g m behind", static_cast<double>(limit.min_separation));
    std::snprintf(line, sizeof line,
                  "  the screen-space limit (%d layer%s%s, thickness %s%s) is what a perfect screen-space method would "
                  "output\n",
                  limit.layers, limit.layers == 2 ? "s" : "", separation, thickness_name(limit.thickness).c_str(),
                  accuracy.limit->from_cache ? ", cached" : "");
    out << line;
  }
  const MetricColumns columns = summary_metric_columns(8, 4);
  std::snprintf(line, sizeof line, "%-20s", "image");
  out << line << metric_header(columns) << (accuracy.limit ? "  rmse vs limit" : "") << "\n";
  const auto print_row = [&](const std::string& name, const ErrorStats& all, const std::optional<AoComparison>& limit) {
    std::snprintf(line, sizeof line, "%-20s", name.c_str());
    out << line << metric_cells(columns, all);
    if (limit) {
      std::snprintf(line, sizeof line, "  %13.4f", limit->all[kRmse]);
      out << line;
    }
    out << "\n";
  };
  for (const AoAccuracy& image : accuracy.images)
    print_row(image.pass + "." + image.slot, image.comparison.all, image.against_limit);
  if (accuracy.limit)
    print_row("screen-space limit", accuracy.limit->comparison.all, std::nullopt);
  if (accuracy.final_vs_no_ao && accuracy.final_vs_reference) {
    std::snprintf(line, sizeof line,
                  "pixels different, ignore nothing / ignore less: final vs no AO %.2f %% / %.2f %%, "
                  "final vs reference-shaded %.2f %% / %.2f %%\n",
                  accuracy.final_vs_no_ao->ignore_nothing_percent, accuracy.final_vs_no_ao->ignore_less_percent,
                  accuracy.final_vs_reference->ignore_nothing_percent, accuracy.final_vs_reference->ignore_less_percent);
    out << line;
  }
}

}  // namespace aolab
