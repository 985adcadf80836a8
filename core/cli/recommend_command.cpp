#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
#include "io/config_values.hpp"
#include "tune/recommendation.hpp"
#include "tune/tune_objective.hpp"

#include <iostream>
#include <optional>
#include <vector>

namespace aolab {

namespace {

struct RecommendArgs {
  RecommendQuery query;
  std::optional<double> budget;
  std::vector<std::filesystem::path> folders;
};

void declare_recommend_options(CLI::App& command, RecommendArgs& args) {
  add_budget(command, "--budget-ms", args.budget, "the time the AO pass and blur may take, in ms")->required();
  add_parsed<std::optional<double>>(
      command, "--radius", "R", args.query.radius,
      [](const std::string& text) { return parse_positive("--radius", text); }, "only settings at this radius in metres");
  add_parsed<std::size_t>(
      command, "--metric", "M", args.query.metric,
      [](const std::string& name) {
        try {
          return parse_ranking_metric(name);
        } catch (const std::invalid_argument& error) {
          throw UsageError(std::string("--metric: ") + error.what());
        }
      },
      "the metric ranked, any declared metric that ranks, the way its declaration says is better")
      ->default_str(std::string(metric_name(args.query.metric)));
  add_paths(command, "folders", "DIR", args.folders, "bench or tune folders")->required();
}

int recommend_command(RecommendArgs& args) {
  RecommendQuery& query = args.query;
  const std::optional<double>& budget = args.budget;
  const std::vector<std::filesystem::path>& folders = args.folders;
  query.budget_ms = *budget;
  std::vector<ResultRow> rows;
  std::string where;
  for (const std::filesystem::path& folder : folders) {
    try {
      const std::vector<ResultRow> found = read_result_rows(folder);
      rows.insert(rows.end(), found.begin(), found.end());
    } catch (const std::runtime_error& error) {
      throw UsageError(error.what());
    }
    where += (where.empty() ? "" : ", ") + folder.string();
  }
  const std::vector<MeasuredSetting> settings = measured_settings(rows, query);
  if (settings.empty())
    throw UsageError(where + ": no rows with err.*." + std::string(metric_name(query.metric)) + " and a time" +
                     (query.radius ? " at radius " + format_number(*query.radius) + " m" : std::string()));
  const std::optional<MeasuredSetting> best = recommend(settings, *budget);
  if (!best) {
    throw UsageError("--budget-ms " + format_number(*budget) + ": nothing in " + where +
                     " fits: the cheapest is " + describe_setting(cheapest(settings), query.metric));
  }
  std::cout << "within " << format_number(*budget) << " ms: " << describe_setting(*best, query.metric) << " (the most accurate of "
            << settings.size() << " settings in " << where << ")\n";
  return 0;
}

}  // namespace

Command declare_recommend(CLI::App& aolab) {
  return declare_command<RecommendArgs>(
      aolab, "recommend",
      "Prints the most accurate technique and parameters within a time budget, from bench and tune folders. The AO "
      "pass and blur fit the budget; the settings come from the results.jsonl of bench folders and the evaluations.jsonl of tune folders (at the largest size among them; "
      "errors and times are means over the views of a setting).",
      declare_recommend_options, recommend_command);
}

}  // namespace aolab
