#include "bench/report_script.hpp"
#include "cli/commands.hpp"
#include "cli/output_folder.hpp"
#include "cli/pipeline_options.hpp"
#include "cli/progress_bar.hpp"
#include "cli/reference_options.hpp"
#include "cli/usage_error.hpp"
#include "io/config_values.hpp"
#include "pipeline/technique_pass.hpp"
#include "pipeline/technique_switch.hpp"
#include "tune/recommendation.hpp"
#include "tune/tune_report.hpp"
#include "tune/view_sets.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

namespace aolab {

namespace {

struct ViewChoice {
  std::optional<std::string> scene;  // the config's when empty
  std::optional<std::string> view;   // the config's camera when empty
  std::string text() const { return scene.value_or("") + "/" + view.value_or(""); }  // for the identity
};

struct TuneArgs {
  std::vector<std::string> config_args;  // the config file, --set and --size, as typed
  std::vector<std::string> plain_args;   // the config file and --set: what tuned.yaml is written from
  std::filesystem::path config_file;
  std::vector<ViewChoice> views;
  std::optional<std::vector<ViewChoice>> validation;  // unset: the validation set with the tuning set
  ReferenceOptions reference;
  std::size_t metric = kRmse;  // an index into metrics()
  ViewAggregate aggregate = ViewAggregate::Mean;
  double prior_weight = 0;
  std::vector<std::string> params;
  SearchSettings search;
  std::optional<std::filesystem::path> out;
  bool chart = true;
  bool all_techniques = false;
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    if (end > start) parts.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

std::vector<ViewChoice> parse_validate(const std::string& text) {
  std::vector<ViewChoice> views;
  if (text == "none") return views;
  for (const std::string& pair : split(text, ',')) {
    const std::size_t colon = pair.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == pair.size())
      throw UsageError("--validate expects SCENE:VIEW,... (e.g. creature:three_quarter,village:street) or none, got '" +
                       text + "'");
    views.push_back({pair.substr(0, colon), pair.substr(colon + 1)});
  }
  return views;
}

// Each --view adds a view of the latest --scene (or of the config's scene); a --scene that no
// --view follows adds that scene with the config's camera.
void add_view_option(TuneArgs& parsed, const std::string& arg, const std::string& value, bool& scene_open) {
  if (arg == "--scene") {
    parsed.views.push_back({value, {}});
    scene_open = true;
    return;
  }
  if (scene_open) parsed.views.back().view = value;
  else parsed.views.push_back({parsed.views.empty() ? std::nullopt : parsed.views.back().scene, value});
  scene_open = false;
}

TuneArgs parse_tune_args(std::span<const std::string> args) {
  TuneArgs parsed;
  bool scene_open = false;
  bool has_radius = false;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--scene" || arg == "--view") add_view_option(parsed, arg, reader.value_of(arg), scene_open);
    else if (arg == "--size") parsed.config_args.insert(parsed.config_args.end(), {arg, reader.value_of(arg)});
    else if (arg == "--set") {
      const std::string& change = reader.value_of(arg);
      parsed.config_args.insert(parsed.config_args.end(), {arg, change});
      parsed.plain_args.insert(parsed.plain_args.end(), {arg, change});
    } else if (arg == "--reference-radius") {
      parsed.reference.radius = parse_positive(arg, reader.value_of(arg));
      has_radius = true;
    } else if (arg == "--rays" || arg == "--falloff") parsed.reference.parse(arg, reader);
    else if (arg == "--budget-ms") parsed.search.budget_ms = parse_budget(arg, reader.value_of(arg));
    else if (arg == "--metric") {
      try {
        parsed.metric = parse_tune_metric(reader.value_of(arg));
      } catch (const std::invalid_argument& error) {
        throw UsageError(std::string("--metric: ") + error.what());
      }
    } else if (arg == "--objective") {
      const std::string& value = reader.value_of(arg);
      if (value != "mean" && value != "worst") throw UsageError("--objective expects mean or worst, got '" + value + "'");
      parsed.aggregate = value == "worst" ? ViewAggregate::Worst : ViewAggregate::Mean;
    } else if (arg == "--prior") parsed.prior_weight = parse_positive(arg, reader.value_of(arg));
    else if (arg == "--starts") parsed.search.starts = parse_count(arg, reader.value_of(arg), 1, 1000);
    else if (arg == "--params") parsed.params = split(reader.value_of(arg), ',');
    else if (arg == "--evaluations") parsed.search.evaluations = parse_count(arg, reader.value_of(arg), 1, 100000);
    else if (arg == "--seed") parsed.search.seed = static_cast<std::uint64_t>(parse_count(arg, reader.value_of(arg), 0));
    else if (arg == "--validate") parsed.validation = parse_validate(reader.value_of(arg));
    else if (arg == "--out") parsed.out = reader.value_of(arg);
    else if (arg == "--no-chart") parsed.chart = false;
    else if (arg == "--all-techniques") parsed.all_techniques = true;
    else if (arg.starts_with("-")) throw UsageError("unknown option '" + arg + "' for 'tune'");
    else {
      parsed.config_args.push_back(arg);
      parsed.plain_args.push_back(arg);
      parsed.config_file = arg;
    }
  }
  if (!has_radius)
    throw UsageError("'tune' needs --reference-radius R: the radius in metres of the ray-traced AO to fit");
  if (parsed.views.empty()) {  // the tuning set, checked against the validation set unless told otherwise
    for (const SceneView& view : tuning_views()) parsed.views.push_back({view.scene, view.view});
    if (!parsed.validation) {
      parsed.validation.emplace();
      for (const SceneView& view : validation_views()) parsed.validation->push_back({view.scene, view.view});
    }
  }
  return parsed;
}

PipelineOptions pipeline_options(const std::vector<std::string>& args) {
  PipelineOptions options;
  ArgumentReader reader(args);
  while (!reader.done()) options.parse("tune", reader.next(), reader);
  return options;
}

PipelineConfig load_config(const std::vector<std::string>& args, const PluginRegistry& plugins) {
  return pipeline_options(args).load("tune", plugins);
}

// The config with `technique` (when given) running as its AO pass, as the viewer switches it.
PipelineConfig running(PipelineConfig config, const PluginDescriptor* technique, const PluginRegistry& plugins) {
  if (!technique) return config;
  return with_technique(config, technique_pass(config), *technique, plugins);
}

ViewSpec load_view(const TuneArgs& parsed, const ViewChoice& choice, const PluginDescriptor* technique,
                   const PluginRegistry& plugins) {
  std::vector<std::string> args = parsed.config_args;
  if (choice.scene) args.insert(args.end(), {"--scene", *choice.scene});
  if (choice.view) args.insert(args.end(), {"--view", *choice.view});
  PipelineConfig config = running(load_config(args, plugins), technique, plugins);
  const std::string scene = config.scene;
  return {scene + "/" + choice.view.value_or("camera"), std::move(config)};
}

// Everything the evaluations depend on, as typed: the identity of the folder.
std::vector<std::string> option_texts(const TuneArgs& parsed) {
  std::vector<std::string> texts = parsed.config_args;
  for (const ViewChoice& view : parsed.views) texts.push_back(view.text());
  return texts;
}

TunePlan plan_tune(const TuneArgs& parsed, const PluginDescriptor* technique, const PluginRegistry& plugins) {
  PipelineConfig config = running(load_config(parsed.plain_args, plugins), technique, plugins);
  SearchSpace space(config, parsed.params, "--params");
  TunePlan plan{std::move(config), {}, {}, std::move(space), {},
                parsed.metric, parsed.aggregate, parsed.prior_weight, parsed.search, {}, {}};
  for (const ViewChoice& view : parsed.views) plan.views.push_back(load_view(parsed, view, technique, plugins));
  for (const ViewChoice& view : parsed.validation.value_or(std::vector<ViewChoice>{}))
    plan.validation.push_back(load_view(parsed, view, technique, plugins));
  plan.reference = parsed.reference.settings(plan.config);
  std::vector<std::string> texts = option_texts(parsed);
  if (technique) texts.push_back(std::string("technique ") + technique->id);
  plan.identity_hash = tune_identity_hash(plan, texts);
  plan.context = pipeline_options(parsed.plain_args).context;
  return plan;
}

TuneProgress progress_bars(std::unique_ptr<ProgressBar>& evaluations, std::unique_ptr<ProgressBar>& reference,
                           std::size_t metric) {
  TuneProgress progress;
  progress.reference = [&reference](const std::string& what, int done, int total) {
    if (!reference) {
      if (done >= total) return;  // the end of a trace already shown
      reference = std::make_unique<ProgressBar>("reference " + what);
    }
    reference->update(done, total);
    if (done < total) return;
    reference->finish();
    reference.reset();
  };
  progress.evaluations = [&evaluations, metric](int done, int total, const SearchPoint& best) {
    if (!evaluations) evaluations = std::make_unique<ProgressBar>("tune " + std::to_string(total) + " evaluations");
    char note[96];
    std::snprintf(note, sizeof note, "best %s %.4f in %.2f ms", std::string(metric_name(metric)).c_str(), best.error,
                  best.ms);
    evaluations->update(done, total, note);
  };
  return progress;
}

// Tunes one plan into `folder` and writes what it found; the exit code.
int tune_into(const TuneArgs& parsed, const TunePlan& plan, const PluginRegistry& plugins,
              const std::filesystem::path& folder) {
  std::unique_ptr<ProgressBar> evaluations_bar, reference_bar;
  const TuneOutcome outcome = run_tune(plan, plugins, folder, progress_bars(evaluations_bar, reference_bar, plan.metric));
  if (evaluations_bar) evaluations_bar->finish();
  write_tuned_yaml(folder / "tuned.yaml", plan, outcome);
  write_tune_json(folder / "tune.json", plan, outcome);
  print_tune_table(std::cout, plan, outcome);
  if (!outcome.after_fits_remeasured)
    std::cerr << "aolab: warning: timed again, no candidate stayed within " << format_number(*plan.search.budget_ms)
              << " ms: the machine is noisy or the budget is tight; tuned.yaml holds the best as first measured\n";
  std::cout << "wrote " << (folder / "tuned.yaml").string() << " and " << (folder / "tune.json").string() << "\n";
  if (!parsed.chart) return 0;
  return announce_script_outcome(run_tune_chart_script(folder), {"the chart", (folder / "search.png").string(),
                                                                 "evaluations", folder / "evaluations.csv", ""});
}

// --all-techniques: every technique that can run as the AO pass tuned into DIR/<id>, then the most
// accurate of all their evaluations at each budget.
int tune_all_techniques(const TuneArgs& parsed, const PluginRegistry& plugins, const std::filesystem::path& folder) {
  const PipelineConfig config = load_config(parsed.plain_args, plugins);
  std::vector<TunePlan> plans;
  std::vector<std::string> ids;
  for (const PluginDescriptor* technique : compatible_techniques(config, technique_pass(config), plugins)) {
    plans.push_back(plan_tune(parsed, technique, plugins));
    ids.emplace_back(technique->id);
  }
  int status = 0;
  std::vector<ResultRow> rows;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    std::cout << "== " << ids[i] << "\n";
    status = std::max(status, tune_into(parsed, plans[i], plugins, folder / ids[i]));
    const std::vector<ResultRow> found = read_result_rows(folder / ids[i]);
    rows.insert(rows.end(), found.begin(), found.end());
  }
  const std::vector<MeasuredSetting> settings = measured_settings(rows, {});
  std::cout << "the most accurate of " << settings.size() << " settings (rmse over the tuned views):\n";
  for (const double budget : budget_steps(settings))
    if (const std::optional<MeasuredSetting> best = recommend(settings, budget))
      std::cout << "  within " << format_number(budget) << " ms: " << describe_setting(*best, kRmse) << "\n";
  return status;
}

}  // namespace

int tune_command(std::span<const std::string> args) {
  const TuneArgs parsed = parse_tune_args(args);
  const PluginRegistry plugins = load_plugins_or_warn();
  const std::filesystem::path default_folder = std::filesystem::path("out") / "tune" / parsed.config_file.stem();
  if (parsed.all_techniques) {
    const std::filesystem::path folder = parsed.out.value_or(default_folder.string() + "-all");
    require_output_folder(folder);
    return tune_all_techniques(parsed, plugins, folder);
  }
  const TunePlan plan = plan_tune(parsed, nullptr, plugins);
  const std::filesystem::path folder = parsed.out.value_or(default_folder);
  require_output_folder(folder);
  return tune_into(parsed, plan, plugins, folder);
}

}  // namespace aolab
