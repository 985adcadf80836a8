// The error statistics aolab reports, each declared once: its id (the JSON key, the bench column's
// last part, a `tune --metric` choice), what it means, which way is better and its range, and the
// function that computes it. Every output that shows statistics (run's table, compare, timings.json,
// bench rows, tune's objective) lists them from this table.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {

// The pixels one set of statistics covers, in one order.
struct ErrorSamples {
  std::vector<double> reference;
  std::vector<double> estimate;  // a non-finite estimate as reference - 1 (usable_estimate)
  std::vector<double> ssim;      // the masked SSIM map at each pixel
  std::size_t nonfinite = 0;     // estimates that were NaN or infinite
};

// Which values are better: lower, higher, nearer zero (a signed error), or none (a fitted
// coefficient that describes, not ranks).
enum class Better { Lower, Higher, NearZero, Neither };

struct Metric {
  std::string id;
  std::string meaning;  // one line
  Better better;
  double min, max;      // the range its values take
  double empty;         // its value over no pixels
  bool in_summary;      // a column of the accuracy table `aolab run --reference` prints
  bool whole;           // a count, shown without decimals
  std::function<double(const ErrorSamples&)> compute;  // called with at least one pixel
};

// The declared metrics: the built-in ones first, in the order of kRmse ... kNonfinite.
const std::vector<Metric>& metrics();
// Declares one more (a test's, or a lab's own); returns its index. Ids are unique.
std::size_t declare_metric(Metric metric);

// The metric as an error to minimise: the value where lower is better, max - value where higher
// is, |value| where nearer zero is; nothing for a metric that does not rank (std::nullopt).
std::optional<double> metric_error(const Metric& metric, double value);

// The index of the declared metric `name` that ranks (tune's objective, recommend's order); throws
// std::invalid_argument naming those that do.
std::size_t parse_ranking_metric(std::string_view name);

// The built-in metrics' indices.
inline constexpr std::size_t kRmse = 0, kMae = 1, kBias = 2, kP99Abs = 3, kSsim = 4, kFitGain = 5, kFitOffset = 6,
                             kFittedRmse = 7, kNonfinite = 8;

}  // namespace aolab
