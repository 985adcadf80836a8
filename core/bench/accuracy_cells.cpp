#include "bench/accuracy_cells.hpp"

#include "bench/bench_images.hpp"
#include "reference/run_reference.hpp"

#include <cmath>

namespace aolab {
namespace {

void add_stats(ResultRow& row, const std::string& prefix, const ErrorStats& stats) {
  row.set(prefix + ".pixels", static_cast<double>(stats.pixels));
  row.set(prefix + ".rmse", stats.rmse);
  row.set(prefix + ".mae", stats.mae);
  row.set(prefix + ".bias", stats.bias);
  row.set(prefix + ".p99_abs", stats.p99_abs);
  row.set(prefix + ".ssim", stats.ssim);
  row.set(prefix + ".fit_gain", stats.fit_gain);
  row.set(prefix + ".fit_offset", stats.fit_offset);
  row.set(prefix + ".fitted_rmse", stats.fitted_rmse);
}

}  // namespace

void add_accuracy_cells(ResultRow& row, const PipelineRun& run, const Combination& combination,
                        const ReferenceSpec& spec, const std::filesystem::path& folder,
                        const ReferenceProgress& progress) {
  const std::optional<float> radius = ao_radius(run.config());
  row.set("ref.rays", spec.rays);
  row.set("ref.falloff", std::string(falloff_name(spec.falloff)));
  row.set("radius", radius ? static_cast<double>(*radius) : NAN);
  if (!radius) return;
  const RunReference reference =
      reference_for_run(run, {spec.rays, *radius, spec.falloff}, reference_cache_dir(), progress);
  const Image geometry = geometry_mask(reference.visibility);
  const std::vector<AoImage> images = ao_images(run);
  for (const AoImage& image : images) {
    const AoComparison comparison = compare_ao(reference.visibility, image.visibility, geometry, &reference.depth);
    const std::string prefix = "err." + image.pass;
    add_stats(row, prefix, comparison.all);
    for (const RegionStats& region : comparison.regions) add_stats(row, prefix + "." + region.region, region.stats);
  }
  row.set("final_ao", images.empty() ? "" : images.back().pass);
  if (!combination.saves_images) return;
  const SavedImages saved = save_images(folder, combination, *radius, reference.visibility, images);
  row.set("images", saved.prefix);
  row.set("ref.image", saved.reference);
}

}  // namespace aolab
