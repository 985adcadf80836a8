// The metrics as JSON, one shape for `aolab compare --json`, `aolab run --reference` and the benchmarks;
// and their declarations, for the chart scripts.
#pragma once

#include "io/json.hpp"
#include "metrics/error_metrics.hpp"
#include "metrics/image_difference.hpp"

namespace aolab {

// {"pixels", then every declared metric by its id}
Json error_stats_json(const ErrorStats& stats);

// {"all": stats, then one key per region ("silhouette", "border", "open_floor"): stats}
Json comparison_json(const AoComparison& comparison);

// Every declared metric: [{"id", "meaning", "better": "lower", "higher", "near_zero" or "neither",
// "min", "max" (null where unbounded)}]: what the chart scripts know of the metrics.
Json metric_declarations_json();

// {"ignore_nothing_percent", "ignore_less_percent"}
Json different_pixels_json(const DifferentPixels& difference);

}  // namespace aolab
