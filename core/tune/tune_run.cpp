#include "tune/tune_run.hpp"

#include "bench/folder_lock.hpp"
#include "bench/machine_info.hpp"
#include "bench/results_store.hpp"
#include "bench/row_cells.hpp"
#include "bench/sweep_identity.hpp"
#include "gl/context.hpp"
#include "pipeline/content_hash.hpp"
#include "pipeline/technique_pass.hpp"
#include "io/config_values.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

namespace aolab {
namespace {

constexpr int kSearchFrames = 3;     // a median of 3 frames for each candidate
constexpr int kRemeasureFrames = 9;  // and of 9 for the best ones, since the machine is noisy
constexpr int kRemeasuredCandidates = 3;

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ",") + name;
  return text;
}

double mean_of(const Measurement& measurement, std::size_t metric) {
  double sum = 0;
  for (const ErrorStats& view : measurement.views) sum += view[metric];
  return sum / static_cast<double>(measurement.views.size());
}

double objective_error(const Measurement& measurement, const TunePlan& plan) {
  double sum = 0, worst = 0;
  for (const ErrorStats& view : measurement.views) {
    const double error = metric_error(view, plan.metric);
    sum += error;
    worst = std::max(worst, error);
  }
  return plan.aggregate == ViewAggregate::Worst ? worst : sum / static_cast<double>(measurement.views.size());
}

double prior_penalty(const TunePlan& plan, std::span<const double> unit) {
  if (plan.prior_weight == 0 || unit.empty()) return 0;
  const std::vector<double> defaults = plan.space.default_point();
  double squares = 0;
  for (std::size_t i = 0; i < unit.size(); ++i) squares += (unit[i] - defaults[i]) * (unit[i] - defaults[i]);
  return plan.prior_weight * squares / static_cast<double>(unit.size());
}

// One evaluation as DIR/evaluations.jsonl keeps it, in the columns of a bench row where they mean
// the same (technique, params, radius, ao_pass, final_ao, err.<final>.<stat>), the errors being
// means over the views, one per declared metric; ao_ms is the AO passes' time.
ResultRow evaluation_row(const TunePlan& plan, const TuneObjective& objective, const SearchPoint& point,
                         const Measurement& measurement, int index, const std::string& renderer) {
  const PassConfig& technique = plan.config.passes[static_cast<std::size_t>(technique_pass(plan.config))];
  const PipelineConfig& sized = plan.views.front().config;
  ResultRow row;
  row.set("key", point.key);
  row.set("index", index);
  row.set("technique", technique.plugin);
  row.set("config", plan.config.file.string());
  row.set("params", point.key);
  row.set("views", joined(objective.view_names()));
  row.set("width", sized.width);
  row.set("height", sized.height);
  row.set("radius", std::stod(format_number(plan.reference.radius)));
  row.set("ao_pass", technique.name);
  row.set("final_ao", objective.final_ao_pass());
  row.set("metric", std::string(metric_name(plan.metric)));
  row.set("error", point.error);
  row.set("ao_ms", point.ms);
  const std::string prefix = "err." + objective.final_ao_pass() + ".";
  for (std::size_t i = 0; i < metrics().size(); ++i) row.set(prefix + metrics()[i].id, mean_of(measurement, i));
  add_machine_cells(row, machine_info(), renderer);
  return row;
}

// The values as the folder keeps them (9 significant digits), for a fresh evaluation too: a rerun
// that reads them back then takes every step of the search exactly as the first run did.
SearchPoint as_recorded(const ResultRow& row, const std::string& key) {
  return {{}, key, std::stod(row.text("error")), std::stod(row.text("ao_ms"))};
}

const ResultRow* find_row(const ResultsStore& store, const std::string& key) {
  for (const ResultRow& row : store.rows())
    if (row.text("key") == key) return &row;
  return nullptr;
}

// The best candidates, timed again: the most accurate that still fits the budget wins.
const SearchPoint& remeasured_best(const TunePlan& plan, TuneObjective& objective,
                                   const std::vector<SearchPoint>& points, TuneOutcome& outcome) {
  std::vector<const SearchPoint*> fitting;
  for (const SearchPoint& point : points)
    if (within_budget(point, plan.search)) fitting.push_back(&point);
  std::stable_sort(fitting.begin(), fitting.end(),
                   [](const SearchPoint* a, const SearchPoint* b) { return a->error < b->error; });
  if (!plan.search.budget_ms) return *fitting.front();
  for (std::size_t i = 0; i < fitting.size() && i < kRemeasuredCandidates; ++i)
    if (objective.measure(plan.space, fitting[i]->unit, kRemeasureFrames).ao_ms <= *plan.search.budget_ms)
      return *fitting[i];
  outcome.after_fits_remeasured = false;
  return *fitting.front();
}

TunedSide measure_side(const TunePlan& plan, TuneObjective& objective, TuneObjective* validation,
                       const SearchPoint& point) {
  TunedSide side{point, objective.measure(plan.space, point.unit, kRemeasureFrames), {}};
  side.point.error = objective_error(side.views, plan);
  side.point.ms = side.views.ao_ms;
  if (validation) side.validation = validation->measure(plan.space, point.unit, kRemeasureFrames);
  return side;
}

}  // namespace

std::string tune_identity_hash(const TunePlan& plan, const std::vector<std::string>& option_texts) {
  ContentHash hash;
  hash.add("tune").add(file_text(plan.config.file));
  for (const std::string& text : option_texts) hash.add(text);
  hash.add(std::to_string(plan.reference.rays)).add(format_number(plan.reference.radius));
  hash.add(falloff_name(plan.reference.falloff)).add(metric_name(plan.metric));
  for (const TuneParameter& parameter : plan.space.parameters()) hash.add(parameter.name);
  hash.add(plan.search.budget_ms ? format_number(*plan.search.budget_ms) : "no budget");
  hash.add(std::to_string(plan.search.seed));
  // Added only when not the default, so that the folders of earlier tunes keep their identity.
  if (plan.aggregate == ViewAggregate::Worst) hash.add("worst view");
  if (plan.prior_weight != 0) hash.add("prior " + format_number(plan.prior_weight));
  if (plan.search.starts != 1) hash.add("starts " + std::to_string(plan.search.starts));
  return hash.hex();
}

TuneOutcome run_tune(const TunePlan& plan, const PluginRegistry& plugins, const std::filesystem::path& folder,
                     const TuneProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(folder);
  const FolderLock lock(folder);
  claim_folder(folder, {"tune " + plan.config.file.stem().string(), plan.identity_hash, plan.config.file.string(), 0,
                        "all"});
  ResultsStore store(folder, "evaluations");
  const std::unique_ptr<GlContext> context = create_context(plan.context, 64, 64);
  const auto traced = [&](const std::string& what) {
    return [&progress, what](int done, int total) {
      if (progress.reference) progress.reference(what, done, total);
    };
  };
  const std::filesystem::path cache = reference_cache_dir();
  TuneObjective objective(plugins, plan.views, plan.reference, cache, traced("of the tuned views"));
  std::unique_ptr<TuneObjective> validation;
  if (!plan.validation.empty())
    validation = std::make_unique<TuneObjective>(plugins, plan.validation, plan.reference, cache,
                                                 traced("of the validation views"));

  TuneOutcome outcome;
  SearchFunctions functions;
  functions.key = [&](std::span<const double> unit) { return plan.space.describe(unit); };
  functions.evaluate = [&](std::span<const double> unit, const std::string& key) {
    if (const ResultRow* row = find_row(store, key)) {
      ++outcome.already_done;
      return as_recorded(*row, key);
    }
    const Measurement measurement = objective.measure(plan.space, unit, kSearchFrames);
    SearchPoint point{{}, key, objective_error(measurement, plan) + prior_penalty(plan, unit), measurement.ao_ms};
    ResultRow row = evaluation_row(plan, objective, point, measurement, static_cast<int>(store.rows().size()),
                                   context->renderer());
    store.append(row);
    return as_recorded(row, key);
  };
  functions.progress = progress.evaluations;
  const std::vector<double> start_unit = plan.space.unit_point(plan.views.front().config);
  outcome.points = run_search(start_unit, plan.search, functions);

  outcome.before = measure_side(plan, objective, validation.get(), outcome.points.front());
  outcome.after = measure_side(plan, objective, validation.get(), remeasured_best(plan, objective, outcome.points, outcome));
  outcome.view_names = objective.view_names();
  if (validation) outcome.validation_names = validation->view_names();
  outcome.final_ao_pass = objective.final_ao_pass();
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace aolab
