#include "metrics/metrics_json.hpp"

namespace aolab {

Json error_stats_json(const ErrorStats& stats) {
  Json json = {{"pixels", stats.pixels}};
  for (std::size_t i = 0; i < metrics().size(); ++i) json[metrics()[i].id] = stats[i];
  return json;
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
