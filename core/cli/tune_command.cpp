#include "bench/report_script.hpp"
#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/output_folder.hpp"
#include "cli/pipeline_options.hpp"
#include "cli/progress_bar.hpp"
#include "cli/reference_options.hpp"
#include "cli/usage_error.hpp"
#include "io/config_values.hpp"
#include "pipeline/technique_pass.hpp"
#include "pipeline/technique_switch.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/scene_loader.hpp"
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

// Each --view adds a view of the latest --scene (or of the config's scene); a --scene that no
// --view follows adds that scene with the config's camera.
struct ViewList {
  std::vector<ViewChoice> views;
  bool scene_open = false;

  void add_scene(const std::string& scene) {
    views.push_back({scene, {}});
    scene_open = true;
  }
  void add_view(const std::string& view) {
    if (scene_open) views.back().view = view;
    else views.push_back({views.empty() ? std::nullopt : views.back().scene, view});
    scene_open = false;
  }
};

struct TuneArgs {
  PipelineOptions pipeline;         // the config file, --size and --set
  std::vector<std::string> typed;   // --size and --set as typed, in order: part of the folder's identity
  ViewList views;
  std::optional<std::vector<ViewChoice>> validation;  // unset: the validation set with the tuning set
  ReferenceOptions reference;
  std::size_t metric = kRmse;  // an index into metrics()
  ViewAggregate aggregate = ViewAggregate::Mean;
  double prior_weight = 0;
  std::vector<std::string> params;
  SearchSettings search;
  std::optional<std::filesystem::path> out;
  bool no_chart = false;
  bool all_techniques = false;
};

ViewChoice parse_scene_view(const std::string& pair) {
  const std::size_t colon = pair.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == pair.size())
    throw UsageError("--validate expects SCENE:VIEW,... (e.g. creature:three_quarter,village:street) or none, got '" +
                     pair + "'");
  return {pair.substr(0, colon), pair.substr(colon + 1)};
}

// --validate's items: "none" alone, or SCENE:VIEW pairs.
std::vector<ViewChoice> parse_validation(const std::vector<std::string>& items) {
  std::vector<ViewChoice> views;
  if (items.size() == 1 && items[0] == "none") return views;
  for (const std::string& item : items) views.push_back(parse_scene_view(item));
  return views;
}

ViewAggregate parse_objective(const std::string& name) {
  if (name == "mean") return ViewAggregate::Mean;
  if (name == "worst") return ViewAggregate::Worst;
  throw UsageError("--objective expects mean or worst, got '" + name + "'");
}

void declare_tune_options(CLI::App& command, TuneArgs& args) {
  add_config_argument(command, args.pipeline);
  add_positive(command, "--reference-radius", "R", args.reference.radius,
               "the radius in metres of the ray-traced AO to fit")
      ->required();
  command.add_option_function<std::string>("--scene", [&args](const std::string& scene) { args.views.add_scene(scene); },
                                           "adds SCENE's views that follow (or the config's camera in it)")
      ->type_name("SCENE")
      ->trigger_on_parse();
  command.add_option_function<std::string>("--view", [&args](const std::string& view) { args.views.add_view(view); },
                                           "adds a view of the latest --scene (or of the config's scene) to tune on")
      ->type_name("V")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->trigger_on_parse();
  add_frame_options(command, args.pipeline);
  command.get_option("--size")->each([&args](const std::string& size) { args.typed.insert(args.typed.end(), {"--size", size}); });
  command.get_option("--set")->each([&args](const std::string& change) { args.typed.insert(args.typed.end(), {"--set", change}); });
  add_budget(command, "--budget-ms", args.search.budget_ms, "the AO passes' time limit in ms");
  add_parsed<std::size_t>(
      command, "--metric", "M", args.metric,
      [](const std::string& name) {
        try {
          return parse_ranking_metric(name);
        } catch (const std::invalid_argument& error) {
          throw UsageError(std::string("--metric: ") + error.what());
        }
      },
      "the error to minimise, any declared metric that ranks: rmse, mae, bias as |bias|, p99_abs, ssim as 1 - ssim, "
      "fitted_rmse, nonfinite")
      ->default_str(std::string(metric_name(args.metric)));
  add_list<std::string>(command, "--params", "ID,...", args.params, [](const std::string& id) { return id; },
                        "the parameters searched (default: the AO pass's declared ones and its base's; others as PASS.ID, "
                        "e.g. blur.radius)");
  add_count(command, "--evaluations", args.search.evaluations, 1, 100000, "distinct evaluations");
  add_parsed<std::uint64_t>(
      command, "--seed", "N", args.search.seed,
      [](const std::string& text) { return static_cast<std::uint64_t>(parse_count("--seed", text, 0)); },
      "the Latin hypercube's seed")
      ->default_str(std::to_string(args.search.seed));
  command
      .add_option_function<std::vector<std::string>>(
          "--validate", [&args](const std::vector<std::string>& items) { args.validation = parse_validation(items); },
          "views measured before and after but not tuned on (without --view: the validation set forge/anvil, "
          "creature/back, village/aerial, bunny/profile); none measures none")
      ->delimiter(',')
      ->expected(1)
      ->type_name("SCENE:VIEW,...|none");
  add_parsed<ViewAggregate>(command, "--objective", "mean|worst", args.aggregate, parse_objective,
                            "what the search minimises over the views: their mean error or the worst")
      ->default_str("mean");
  add_parsed<double>(
      command, "--prior", "W", args.prior_weight,
      [](const std::string& text) { return static_cast<double>(parse_positive("--prior", text)); },
      "adds W times the mean squared distance from the declared defaults in the unit cube")
      ->default_str("0");
  add_count(command, "--starts", args.search.starts, 1, 1000,
            "the local search runs from the best N points of the hypercube, sharing the evaluations left");
  add_trace_options(command, args.reference);
  add_path(command, "--out", "DIR", args.out, "where the evaluations and results go (default out/tune/<config name>)");
  command.add_flag("--no-chart", args.no_chart, "skips DIR/search.png");
  command.add_flag("--all-techniques", args.all_techniques,
                   "tunes every technique that can run as the AO pass into DIR/<technique> and prints the most "
                   "accurate of them all at budgets from the cheapest up");
}

// The config file and --set: what tuned.yaml is written from (--size tunes at a size, not for one).
PipelineOptions without_size(PipelineOptions options) {
  std::erase_if(options.overrides, [](const TypedOverride& change) { return change.option.starts_with("--size "); });
  return options;
}

// The config with `technique` (when given) running as its AO pass, as the viewer switches it.
PipelineConfig running(PipelineConfig config, const PluginDescriptor* technique, const PluginRegistry& plugins) {
  if (!technique) return config;
  return with_technique(config, technique_pass(config), *technique, plugins);
}

// Whether `scene` loads and has no views of its own (the default scene has none).
bool has_no_views(const std::string& scene) {
  if (const SceneDefinition* builtin = find_builtin_scene(scene)) return builtin->views.empty();
  return scene_file_kind(scene) && std::filesystem::exists(scene) && scene_views(scene).empty();
}

// A view that names no view sees its scene through the config's camera, which a scene without
// views needs the config to give.
void check_camera_of(const TuneArgs& parsed, const ViewChoice& choice) {
  if (choice.view || !choice.scene || !has_no_views(*choice.scene) || parsed.pipeline.gives_camera()) return;
  const std::string& scene = *choice.scene;
  throw UsageError(parsed.pipeline.config->string() + " gives no camera for tune's view " + scene + "/camera, scene " +
                   scene + " through the config's camera (the scene has no views): add a camera to the config, or name "
                   "the views to tune on with --scene SCENE --view VIEW");
}

ViewSpec load_view(const TuneArgs& parsed, const ViewChoice& choice, const PluginDescriptor* technique,
                   const PluginRegistry& plugins) {
  check_camera_of(parsed, choice);
  PipelineOptions options = parsed.pipeline;
  if (choice.scene) options.add_scene(*choice.scene);
  options.view = choice.view;
  PipelineConfig config = running(options.load("tune", plugins), technique, plugins);
  const std::string scene = config.scene;
  return {scene + "/" + choice.view.value_or("camera"), std::move(config)};
}

// Everything the evaluations depend on, as typed: the identity of the folder.
std::vector<std::string> option_texts(const TuneArgs& parsed) {
  std::vector<std::string> texts{parsed.pipeline.config->string()};
  texts.insert(texts.end(), parsed.typed.begin(), parsed.typed.end());
  for (const ViewChoice& view : parsed.views.views) texts.push_back(view.text());
  return texts;
}

TunePlan plan_tune(const TuneArgs& parsed, const PluginDescriptor* technique, const PluginRegistry& plugins) {
  PipelineConfig config = running(without_size(parsed.pipeline).load("tune", plugins), technique, plugins);
  SearchSpace space(config, parsed.params, "--params");
  TunePlan plan{std::move(config), {}, {}, std::move(space), {},
                parsed.metric, parsed.aggregate, parsed.prior_weight, parsed.search, {}, {}};
  for (const ViewChoice& view : parsed.views.views) plan.views.push_back(load_view(parsed, view, technique, plugins));
  for (const ViewChoice& view : parsed.validation.value_or(std::vector<ViewChoice>{}))
    plan.validation.push_back(load_view(parsed, view, technique, plugins));
  plan.reference = parsed.reference.settings(plan.config);
  std::vector<std::string> texts = option_texts(parsed);
  if (technique) texts.push_back(std::string("technique ") + technique->id);
  plan.identity_hash = tune_identity_hash(plan, texts);
  plan.context = parsed.pipeline.context;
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
  if (parsed.no_chart) return 0;
  return announce_script_outcome(run_tune_chart_script(folder), {"the chart", (folder / "search.png").string(),
                                                                 "evaluations", folder / "evaluations.csv", ""});
}

// --all-techniques: every technique that can run as the AO pass tuned into DIR/<id>, then the most
// accurate of all their evaluations at each budget.
int tune_all_techniques(const TuneArgs& parsed, const PluginRegistry& plugins, const std::filesystem::path& folder) {
  const PipelineConfig config = without_size(parsed.pipeline).load("tune", plugins);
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

// Without a view, the tuning set, checked against the validation set unless --validate says otherwise.
void add_view_sets(TuneArgs& parsed) {
  if (!parsed.views.views.empty()) return;
  for (const SceneView& view : tuning_views()) parsed.views.views.push_back({view.scene, view.view});
  if (parsed.validation) return;
  parsed.validation.emplace();
  for (const SceneView& view : validation_views()) parsed.validation->push_back({view.scene, view.view});
}

int tune_command(TuneArgs& parsed) {
  add_view_sets(parsed);
  const PluginRegistry plugins = load_plugins_or_warn();
  const std::filesystem::path default_folder = std::filesystem::path("out") / "tune" / parsed.pipeline.config->stem();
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

}  // namespace

Command declare_tune(CLI::App& aolab) {
  return declare_command<TuneArgs>(
      aolab, "tune",
      "Searches the AO pass's parameters for the lowest error against the ray-traced reference of radius R. The error "
      "of the final AO is averaged over the views (each --view of the latest --scene; without any, the tuning set: the "
      "default scene, forge/front, creature/three_quarter, village/street) or is the worst of them, with the AO passes "
      "within the budget: a Latin hypercube, then "
      "NLopt's BOBYQA (COBYLA with a budget). Each evaluation is appended to DIR/evaluations.jsonl, so a rerun "
      "continues. Writes DIR/tuned.yaml (the config with the tuned values), DIR/tune.json (before and after, every "
      "metric and view), DIR/search.png (the search's chart) and prints the table.",
      declare_tune_options, tune_command);
}

}  // namespace aolab
