// The declared metrics as columns of a text table: `aolab compare`'s (every metric) and the
// accuracy table of `aolab run --reference` (the summary ones).
#pragma once

#include "metrics/error_metrics.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace aolab {

struct MetricColumns {
  std::vector<std::size_t> shown;  // indices into metrics()
  int width;                       // at least; a column is as wide as its id
  int decimals;
};

MetricColumns every_metric_column(int width, int decimals);
MetricColumns summary_metric_columns(int width, int decimals);

// Each column's id, right-aligned, every column after a space.
std::string metric_header(const MetricColumns& columns);
// The statistics in those columns; signed where a metric's sign carries meaning.
std::string metric_cells(const MetricColumns& columns, const ErrorStats& stats);

}  // namespace aolab
