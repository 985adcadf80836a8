#include "bench/accuracy_cells.hpp"

#include "bench/bench_images.hpp"
#include "io/config_values.hpp"
#include "reference/run_accuracy.hpp"

#include <cmath>
#include <string>

namespace aolab {
namespace {

void add_stats(ResultRow& row, const std::string& prefix, const ErrorStats& stats) {
  row.set(prefix + ".pixels", static_cast<double>(stats.pixels));
  for (std::size_t i = 0; i < metrics().size(); ++i) row.set(prefix + "." + metrics()[i].id, stats[i]);
}

void add_different(ResultRow& row, const std::string& prefix, const DifferentPixels& different) {
  row.set(prefix + ".ignore_nothing_percent", different.ignore_nothing_percent);
  row.set(prefix + ".ignore_less_percent", different.ignore_less_percent);
}

}  // namespace

void add_comparison(ResultRow& row, const std::string& prefix, const AoComparison& comparison) {
  add_stats(row, prefix, comparison.all);
  for (const RegionStats& region : comparison.regions) add_stats(row, prefix + "." + region.region, region.stats);
}

void add_accuracy_cells(ResultRow& row, const PipelineRun& run, const Combination& combination,
                        const ReferenceSpec& spec, const std::filesystem::path& folder,
                        const ReferenceProgress& progress) {
  const std::optional<float> own_radius = ao_radius(run.config());
  row.set("ref.rays", spec.rays);
  row.set("ref.falloff", std::string(falloff_name(spec.falloff)));
  if (!own_radius) {
    row.set("radius", NAN);
    return;
  }
  const float radius = spec.radius ? static_cast<float>(*spec.radius) : *own_radius;
  // The radius as the config wrote it (0.05, not the float's 0.0500000007).
  row.set("radius", std::stod(format_number(radius)));
  const ReferenceSettings settings{spec.rays, radius, spec.falloff};
  const RunReference reference = reference_for_run(run, settings, reference_cache_dir(), progress);
  std::optional<RunReference> limit;
  if (spec.screen_space_limit) {
    ReferenceSettings limit_settings = settings;
    limit_settings.occluders = Occluders::ScreenSpace;
    limit_settings.thickness = spec.limit_thickness;
    limit_settings.layers = spec.limit_layers;
    limit_settings.min_separation = second_layer_separation(run.config()).value_or(kDefaultMinSeparation);
    row.set("ref.limit_thickness", std::isinf(spec.limit_thickness) ? "infinite" : format_number(spec.limit_thickness));
    row.set("ref.limit_layers", spec.limit_layers);
    limit = reference_for_run(run, limit_settings, reference_cache_dir(), progress);
  }
  const RunAccuracy accuracy = measure_accuracy(run, reference, limit ? &*limit : nullptr);
  for (const AoAccuracy& image : accuracy.images) {
    add_comparison(row, "err." + image.pass, image.comparison);
    if (image.against_limit) add_comparison(row, "err_vs_limit." + image.pass, *image.against_limit);
  }
  if (accuracy.limit) add_comparison(row, "limit", accuracy.limit->comparison);
  row.set("final_ao", accuracy.images.empty() ? "" : accuracy.images.back().pass);
  if (accuracy.final_vs_no_ao) add_different(row, "diff.final_vs_no_ao", *accuracy.final_vs_no_ao);
  if (accuracy.final_vs_reference) add_different(row, "diff.final_vs_reference", *accuracy.final_vs_reference);
  if (!combination.saves_images) return;
  const SavedImages saved = save_images(folder, combination, radius, reference.visibility, ao_images(run));
  row.set("images", saved.prefix);
  row.set("ref.image", saved.reference);
}

}  // namespace aolab
