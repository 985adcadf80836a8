#include "metrics/metrics_json.hpp"

namespace aolab {

void write_error_stats(JsonWriter& json, const ErrorStats& stats) {
  json.begin_object()
      .field("pixels", stats.pixels)
      .field("rmse", stats.rmse)
      .field("mae", stats.mae)
      .field("bias", stats.bias)
      .field("p99_abs", stats.p99_abs)
      .field("ssim", stats.ssim)
      .field("fit_gain", stats.fit_gain)
      .field("fit_offset", stats.fit_offset)
      .field("fitted_rmse", stats.fitted_rmse)
      .field("nonfinite", stats.nonfinite)
      .end_object();
}

void write_comparison(JsonWriter& json, const AoComparison& comparison) {
  json.begin_object().key("all");
  write_error_stats(json, comparison.all);
  for (const RegionStats& region : comparison.regions) {
    json.key(region.region);
    write_error_stats(json, region.stats);
  }
  json.end_object();
}

void write_different_pixels(JsonWriter& json, const DifferentPixels& difference) {
  json.begin_object()
      .field("ignore_nothing_percent", difference.ignore_nothing_percent)
      .field("ignore_less_percent", difference.ignore_less_percent)
      .end_object();
}

}  // namespace aolab
