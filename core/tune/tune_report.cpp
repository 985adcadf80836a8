#include "tune/tune_report.hpp"

#include "bench/durable_file.hpp"
#include "metrics/metrics_json.hpp"
#include "pipeline/config_values.hpp"
#include "pipeline/config_writer.hpp"
#include "pipeline/json_writer.hpp"

#include <cstdio>
#include <ctime>
#include <sstream>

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
void write_views(JsonWriter& json, const char* key, const std::vector<std::string>& names, const Measurement& measured) {
  json.key(key).begin_array();
  for (std::size_t i = 0; i < measured.views.size(); ++i) {
    json.begin_object().field("view", names[i]).key("error");
    write_error_stats(json, measured.views[i]);
    json.end_object();
  }
  json.end_array();
}

void write_side(JsonWriter& json, const char* key, const TuneOutcome& outcome, const TunedSide& side) {
  json.key(key).begin_object().field("params", side.point.key).field("error", side.point.error);
  json.field("ao_ms", side.views.ao_ms);
  write_views(json, "views", outcome.view_names, side.views);
  write_views(json, "validation", outcome.validation_names, side.validation);
  json.end_object();
}

void print_rows(std::ostream& out, const TunePlan& plan, const std::vector<std::string>& names, const Measurement& before,
                const Measurement& after, const char* kind) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const ErrorStats &was = before.views[i], &now = after.views[i];
    const double was_error = metric_error(was, plan.metric), now_error = metric_error(now, plan.metric);
    char line[256];
    std::snprintf(line, sizeof line, "%-24s %-9s %-11s %7.4f %7.4f %+6.1f %%   %7.4f %7.4f   %+7.4f %+7.4f\n",
                  names[i].c_str(), kind, std::string(metric_name(plan.metric)).c_str(), was_error, now_error,
                  was_error > 0 ? 100 * (now_error - was_error) / was_error : 0.0, was.rmse, now.rmse, was.bias,
                  now.bias);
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
  std::string comment = "# tuned by aolab tune on " + today_utc() + ": " + std::string(metric_name(plan.metric)) + " " +
                        fixed(outcome.after.point.error, 4) + " (untuned " + fixed(outcome.before.point.error, 4) +
                        ") against the reference at r " + format_number(plan.reference.radius) + " m over " +
                        view_list(outcome.view_names) + " at " + std::to_string(sized.width) + "x" +
                        std::to_string(sized.height) + "; AO " + fixed(outcome.after.point.ms, 2) + " ms";
  if (plan.search.budget_ms) comment += " within a budget of " + format_number(*plan.search.budget_ms) + " ms";
  replace_durably(file, comment + "\n" + pipeline_yaml(tuned_config(plan, outcome)));
}

void write_tune_json(const std::filesystem::path& file, const TunePlan& plan, const TuneOutcome& outcome) {
  std::ostringstream text;
  JsonWriter json(text);
  json.begin_object().field("config", plan.config.file.string());
  json.field("metric", std::string(metric_name(plan.metric)));
  json.key("reference").begin_object().field("radius", static_cast<double>(plan.reference.radius));
  json.field("rays", plan.reference.rays).field("falloff", std::string(falloff_name(plan.reference.falloff))).end_object();
  json.key("budget_ms");
  if (plan.search.budget_ms) json.value(*plan.search.budget_ms);
  else json.value("none");
  json.field("evaluations", outcome.points.size()).field("already_done", outcome.already_done);
  json.field("seconds", outcome.seconds).field("fits_budget_remeasured", outcome.after_fits_remeasured);
  write_side(json, "before", outcome, outcome.before);
  write_side(json, "after", outcome, outcome.after);
  json.end_object();
  text << "\n";
  replace_durably(file, text.str());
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
