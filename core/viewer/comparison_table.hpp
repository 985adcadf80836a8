// The cells of the comparison's tables: every pass's time in A and in B, and both final AO images'
// errors against the reference. Text, so that what the panel shows is what tests read.
#pragma once

#include "metrics/error_metrics.hpp"
#include "viewer/timing_history.hpp"

#include <optional>
#include <string>
#include <vector>

namespace aolab {

struct ComparisonRow {
  std::string label;
  std::string a;
  std::string b;
};

// The frame, then A's passes and the passes only B has, each with its newest wall time in ms
// ("-" where a pipeline has no such pass, "shared" for B's passes in `shared_by_b`: it took A's
// outputs).
std::vector<ComparisonRow> timing_rows(const TimingHistory& a, const TimingHistory& b,
                                       const std::vector<std::string>& shared_by_b = {});
// RMSE, SSIM and bias to 3 decimals ("..." while an error is not measured yet).
std::vector<ComparisonRow> error_rows(const std::optional<ErrorStats>& a, const std::optional<ErrorStats>& b);

}  // namespace aolab
