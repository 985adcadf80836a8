#include "metrics/metrics_json.hpp"

namespace aolab {

Json error_stats_json(const ErrorStats& stats) {
  return {{"pixels", stats.pixels},         {"rmse", stats.rmse},
          {"mae", stats.mae},               {"bias", stats.bias},
          {"p99_abs", stats.p99_abs},       {"ssim", stats.ssim},
          {"fit_gain", stats.fit_gain},     {"fit_offset", stats.fit_offset},
          {"fitted_rmse", stats.fitted_rmse}, {"nonfinite", stats.nonfinite}};
}

Json comparison_json(const AoComparison& comparison) {
  Json json = {{"all", error_stats_json(comparison.all)}};
  for (const RegionStats& region : comparison.regions) json[region.region] = error_stats_json(region.stats);
  return json;
}

Json different_pixels_json(const DifferentPixels& difference) {
  return {{"ignore_nothing_percent", difference.ignore_nothing_percent},
          {"ignore_less_percent", difference.ignore_less_percent}};
}

}  // namespace aolab
