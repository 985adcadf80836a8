// "Which technique for my budget": from the rows of a results folder (a bench's results.jsonl or
// a tune's evaluations.jsonl), the most accurate setting whose AO passes fit a time budget.
#pragma once

#include "bench/result_row.hpp"
#include "metrics/metric.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aolab {

// One setting: the rows of one technique, parameters, size and radius, averaged over their views.
struct MeasuredSetting {
  std::string technique;
  std::string params;
  int width = 0;
  int height = 0;
  double radius = 0;
  double value = 0;  // the mean of err.<final_ao>.<metric>
  double error = 0;  // the value as an error to minimise (metric_error): what recommend ranks by
  double ms = 0;     // the mean time of the AO pass and its blur
  int views = 0;
};

struct RecommendQuery {
  double budget_ms = 0;
  std::optional<double> radius;  // all radii when empty
  std::size_t metric = kRmse;    // a declared metric that ranks (parse_ranking_metric)
};

// The rows of DIR/results.jsonl and DIR/evaluations.jsonl; throws std::runtime_error when there are none.
std::vector<ResultRow> read_result_rows(const std::filesystem::path& folder);
// The settings of the largest size among the rows, at the query's radius; rows without the
// metric or a time are left out.
std::vector<MeasuredSetting> measured_settings(const std::vector<ResultRow>& rows, const RecommendQuery& query);
// The most accurate setting within the budget (the least error, whichever way its metric is
// better); nothing when none fits.
std::optional<MeasuredSetting> recommend(const std::vector<MeasuredSetting>& settings, double budget_ms);
const MeasuredSetting& cheapest(const std::vector<MeasuredSetting>& settings);  // not empty

// "alchemy (ao.samples=8), rmse 0.1100 in 27.00 ms at 1920x1080, r 1 m"
std::string describe_setting(const MeasuredSetting& setting, std::size_t metric);

// Budgets of 1, 2 and 5 times a power of ten from the cheapest setting's time to twice the dearest's.
std::vector<double> budget_steps(const std::vector<MeasuredSetting>& settings);

}  // namespace aolab
