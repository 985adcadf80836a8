#include "metrics/metrics_json.hpp"

#include <cmath>

namespace aolab {
namespace {

const char* better_name(Better better) {
  switch (better) {
    case Better::Lower: return "lower";
    case Better::Higher: return "higher";
    case Better::NearZero: return "near_zero";
    case Better::Neither: return "neither";
  }
  return "neither";
}

Json bound(double value) { return std::isfinite(value) ? Json(value) : Json(); }

}  // namespace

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

Json metric_declarations_json() {
  Json declarations = Json::array();
  for (const Metric& metric : metrics())
    declarations.push_back({{"id", metric.id},
                            {"meaning", metric.meaning},
                            {"better", better_name(metric.better)},
                            {"min", bound(metric.min)},
                            {"max", bound(metric.max)}});
  return declarations;
}

Json different_pixels_json(const DifferentPixels& difference) {
  return {{"ignore_nothing_percent", difference.ignore_nothing_percent},
          {"ignore_less_percent", difference.ignore_less_percent}};
}

}  // namespace aolab
