// The metrics as JSON, one shape for `aolab compare --json`, `aolab run --reference` and the benchmarks.
#pragma once

#include "metrics/error_metrics.hpp"
#include "metrics/image_difference.hpp"
#include "pipeline/json_writer.hpp"

namespace aolab {

// {"pixels", "rmse", "mae", "bias", "p99_abs", "ssim", "fit_gain", "fit_offset", "fitted_rmse", "nonfinite"}
void write_error_stats(JsonWriter& json, const ErrorStats& stats);

// {"all": stats, then one key per region ("silhouette", "border", "open_floor"): stats}
void write_comparison(JsonWriter& json, const AoComparison& comparison);

// {"ignore_nothing_percent", "ignore_less_percent"}
void write_different_pixels(JsonWriter& json, const DifferentPixels& difference);

}  // namespace aolab
