#include "viewer/comparison_table.hpp"

#include <algorithm>
#include <cstdio>

namespace aolab {

namespace {

std::string formatted(const char* format, double value) {
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string newest_ms(const std::deque<float>& series) {
  return series.empty() ? "-" : formatted("%.2f", static_cast<double>(series.back()));
}

std::string pass_ms(const TimingHistory& timings, const std::string& name) {
  const std::vector<TimingHistory::Series>& passes = timings.passes();
  const auto found =
      std::find_if(passes.begin(), passes.end(), [&](const TimingHistory::Series& pass) { return pass.name == name; });
  return found == passes.end() ? "-" : newest_ms(found->wall_ms);
}

}  // namespace

std::vector<ComparisonRow> timing_rows(const TimingHistory& a, const TimingHistory& b,
                                       const std::vector<std::string>& shared_by_b) {
  std::vector<ComparisonRow> rows{{"frame", newest_ms(a.frame_ms()), newest_ms(b.frame_ms())}};
  const auto b_ms = [&](const std::string& name) {
    const bool shared = std::find(shared_by_b.begin(), shared_by_b.end(), name) != shared_by_b.end();
    return shared ? std::string("shared") : pass_ms(b, name);
  };
  for (const TimingHistory* side : {&a, &b})
    for (const TimingHistory::Series& pass : side->passes())
      if (std::none_of(rows.begin(), rows.end(), [&](const ComparisonRow& row) { return row.label == pass.name; }))
        rows.push_back({pass.name, pass_ms(a, pass.name), b_ms(pass.name)});
  return rows;
}

std::vector<ComparisonRow> error_rows(const std::optional<ErrorStats>& a, const std::optional<ErrorStats>& b) {
  const auto cell = [](const std::optional<ErrorStats>& error, std::size_t metric, const char* format) {
    return error ? formatted(format, (*error)[metric]) : std::string("...");
  };
  return {{"RMSE", cell(a, kRmse, "%.3f"), cell(b, kRmse, "%.3f")},
          {"SSIM", cell(a, kSsim, "%.3f"), cell(b, kSsim, "%.3f")},
          {"bias", cell(a, kBias, "%+.3f"), cell(b, kBias, "%+.3f")}};
}

}  // namespace aolab
