#include "metrics/metric_table.hpp"

#include <algorithm>
#include <cstdio>

namespace aolab {
namespace {

bool is_signed(const Metric& metric) { return metric.better == Better::NearZero || metric.better == Better::Neither; }

int column_width(const MetricColumns& columns, const Metric& metric) {
  return std::max(columns.width + (is_signed(metric) ? 1 : 0), static_cast<int>(metric.id.size()));
}

}  // namespace

MetricColumns every_metric_column(int width, int decimals) {
  MetricColumns columns{{}, width, decimals};
  for (std::size_t i = 0; i < metrics().size(); ++i) columns.shown.push_back(i);
  return columns;
}

MetricColumns summary_metric_columns(int width, int decimals) {
  MetricColumns columns{{}, width, decimals};
  for (std::size_t i = 0; i < metrics().size(); ++i)
    if (metrics()[i].in_summary) columns.shown.push_back(i);
  return columns;
}

std::string metric_header(const MetricColumns& columns) {
  std::string text;
  char cell[64];
  for (std::size_t index : columns.shown) {
    const Metric& metric = metrics()[index];
    std::snprintf(cell, sizeof cell, " %*s", column_width(columns, metric), metric.id.c_str());
    text += cell;
  }
  return text;
}

std::string metric_cells(const MetricColumns& columns, const ErrorStats& stats) {
  std::string text;
  char cell[64];
  for (std::size_t index : columns.shown) {
    const Metric& metric = metrics()[index];
    const int width = column_width(columns, metric);
    if (metric.whole) std::snprintf(cell, sizeof cell, " %*.0f", width, stats[index]);
    else if (is_signed(metric)) std::snprintf(cell, sizeof cell, " %+*.*f", width, columns.decimals, stats[index]);
    else std::snprintf(cell, sizeof cell, " %*.*f", width, columns.decimals, stats[index]);
    text += cell;
  }
  return text;
}

}  // namespace aolab
