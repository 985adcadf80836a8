#include "tune/tune_report.hpp"

#include "io/config_values.hpp"
#include "io/durable_file.hpp"
#include "io/json.hpp"
#include "metrics/metrics_json.hpp"
#include "pipeline/config_writer.hpp"

#include <cstdio>
#include <ctime>

namespace aolab {
namespace {

std::string today_utc() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", &utc);
  return text;
}

std::string fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string view_list(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// [{"view": "forge/front", "error": {"rmse", ...}}, ...]
Json views_json(const std::vector<std::string>& names, const Measurement& measured) {
  Json views = Json::array();
  for (std::size_t i = 0; i < measured.views.size(); ++i)
    views.push_back({{"view", names[i]}, {"error", error_stats_json(measured.views[i])}});
  return views;
}

Json side_json(const TuneOutcome& outcome, const TunedSide& side) {
  return {{"params", side.point.key},
          {"error", side.point.error},
          {"ao_ms", side.views.ao_ms},
          {"views", views_json(outcome.view_names, side.views)},
          {"validation", views_json(outcome.validation_names, side.validation)}};
}

void print_rows(std::ostream& out, const TunePlan& plan, const std::vector<std::string>& names, const Measurement& before,
                const Measurement& after, const char* kind) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const ErrorStats &was = before.views[i], &now = after.views[i];
    const double was_error = metric_error(was, plan.metric), now_error = metric_error(now, plan.metric);
    char line[256];
    std::snprintf(line, sizeof line, "%-24s %-9s %-11s %7.4f %7.4f %+6.1f %%   %7.4f %7.4f   %+7.4f %+7.4f\n",
                  names[i].c_str(), kind, std::string(metric_name(plan.metric)).c_str(), was_error, now_error,
                  was_error > 0 ? 100 * (now_error - was_error) / was_error : 0.0, was[kRmse], now[kRmse], was[kBias],
                  now[kBias]);
    out << line;
  }
}

}  // namespace

PipelineConfig tuned_config(const TunePlan& plan, const TuneOutcome& outcome) {
  PipelineConfig tuned = plan.config;
  plan.space.apply(outcome.after.point.unit, tuned);
  return tuned;
}

void write_tuned_yaml(const std::filesystem::path& file, const TunePlan& plan, const TuneOutcome& outcome) {
  const PipelineConfig& sized = plan.views.front().config;
  const std::string objective = (plan.aggregate == ViewAggregate::Worst ? "worst-view " : "mean ") +
                                std::string(metric_name(plan.metric));
  std::string comment = "# tuned by aolab tune on " + today_utc() + ": " + objective + " " +
                        fixed(outcome.after.point.error, 4) + " (untuned " + fixed(outcome.before.point.error, 4) +
                        ") against the reference at r " + format_number(plan.reference.radius) + " m over " +
                        view_list(outcome.view_names) + " at " + std::to_string(sized.width) + "x" +
                        std::to_string(sized.height) + "; AO " + fixed(outcome.after.point.ms, 2) + " ms";
  if (plan.search.budget_ms) comment += " within a budget of " + format_number(*plan.search.budget_ms) + " ms";
  if (plan.prior_weight != 0) comment += "; prior " + format_number(plan.prior_weight);
  replace_durably(file, comment + "\n" + pipeline_yaml(tuned_config(plan, outcome)));
}

void write_tune_json(const std::filesystem::path& file, const TunePlan& plan, const TuneOutcome& outcome) {
  const Json json = {{"config", plan.config.file.string()},
                     {"metric", metric_name(plan.metric)},
                     {"reference",
                      {{"radius", plan.reference.radius},
                       {"rays", plan.reference.rays},
                       {"falloff", falloff_name(plan.reference.falloff)}}},
                     {"budget_ms", plan.search.budget_ms ? Json(*plan.search.budget_ms) : Json("none")},
                     {"evaluations", outcome.points.size()},
                     {"already_done", outcome.already_done},
                     {"seconds", outcome.seconds},
                     {"fits_budget_remeasured", outcome.after_fits_remeasured},
                     {"before", side_json(outcome, outcome.before)},
                     {"after", side_json(outcome, outcome.after)}};
  replace_durably(file, json_text(json));
}

void print_tune_table(std::ostream& out, const TunePlan& plan, const TuneOutcome& outcome) {
  out << "tuned: " << outcome.after.point.key << "\n";
  out << "view                     kind      metric       before   after  change     rmse before/after   bias before/after\n";
  print_rows(out, plan, outcome.view_names, outcome.before.views, outcome.after.views, "tuned");
  print_rows(out, plan, outcome.validation_names, outcome.before.validation, outcome.after.validation, "validated");
  out << "AO time " << fixed(outcome.before.views.ao_ms, 2) << " ms before, " << fixed(outcome.after.views.ao_ms, 2)
      << " ms after (" << outcome.points.size() << " evaluations, " << outcome.already_done << " from the folder, "
      << fixed(outcome.seconds, 0) << " s)\n";
}

}  // namespace aolab
