#include "cli/argument_reader.hpp"
#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
#include "io/config_values.hpp"
#include "tune/recommendation.hpp"
#include "tune/tune_objective.hpp"

#include <iostream>
#include <optional>
#include <stdexcept>
#include <vector>

namespace aolab {

int recommend_command(std::span<const std::string> args) {
  RecommendQuery query;
  std::optional<double> budget;
  std::vector<std::filesystem::path> folders;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--budget-ms") budget = parse_budget(arg, reader.value_of(arg));
    else if (arg == "--radius") query.radius = parse_positive(arg, reader.value_of(arg));
    else if (arg == "--metric") {
      try {
        query.metric = parse_tune_metric(reader.value_of(arg));
      } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--metric: ") + error.what());
      }
    } else if (arg.starts_with("-")) throw UsageError("unknown option '" + arg + "' for 'recommend'");
    else folders.emplace_back(arg);
  }
  if (!budget || folders.empty())
    throw UsageError("'recommend' needs --budget-ms B and a results folder, e.g. aolab recommend --budget-ms 50 out/bench/study");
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

}  // namespace aolab
