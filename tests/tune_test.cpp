// aolab tune and recommend: the search space read from the declarations, the space-filling start,
// a small tune that must improve a bad start, its resume, and recommend's one line.
#include "bench/result_row.hpp"
#include "io/config_error.hpp"
#include "io/json.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"
#include "tune/search_space.hpp"
#include "tune/tune_search.hpp"

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

PipelineConfig load(const std::string& config) {
  return load_pipeline(AOLAB_SOURCE_DIR "/configs/bench/study/" + config, {}, plugins(), builtin_scene_names());
}

const TuneParameter& parameter(const SearchSpace& space, const std::string& name) {
  for (const TuneParameter& candidate : space.parameters())
    if (candidate.name == name) return candidate;
  throw std::out_of_range(name);
}

std::vector<std::string> names(const SearchSpace& space) {
  std::vector<std::string> found;
  for (const TuneParameter& candidate : space.parameters()) found.push_back(candidate.name);
  return found;
}

TEST(TuneSearchSpace, ComesFromTheDeclarations) {
  const SearchSpace space(load("alchemy.yaml"), {}, "--params");
  // Not samples and levels (cost) nor normal (a choice of backend).
  EXPECT_EQ(names(space), (std::vector<std::string>{"radius", "sigma", "beta", "k", "epsilon"}));
  const TuneParameter& radius = parameter(space, "radius");
  EXPECT_TRUE(radius.log_scale);  // [0.01, 100] m spans four decades
  EXPECT_DOUBLE_EQ(radius.value_at(0), 0.01);
  EXPECT_DOUBLE_EQ(radius.value_at(0.5), 1);
  EXPECT_DOUBLE_EQ(radius.value_at(1), 100);
  EXPECT_NEAR(radius.unit_of(1), 0.5, 1e-12);
  const std::vector<std::string> requested = {"samples"};
  const SearchSpace with_samples(load("alchemy.yaml"), requested, "--params");
  const TuneParameter& samples = parameter(with_samples, "samples");
  EXPECT_TRUE(samples.log_scale);
  EXPECT_EQ(samples.value_at(0.5), 8);  // sqrt(1 * 64), an integer
  EXPECT_EQ(samples.value_at(0.51), 8);
  EXPECT_FALSE(parameter(space, "beta").log_scale);   // [0, 0.1] starts at 0
  EXPECT_FALSE(parameter(space, "sigma").log_scale);  // [0, 10]
  EXPECT_DOUBLE_EQ(parameter(space, "sigma").value_at(0.12345), 1.235);  // four significant digits
}

TEST(TuneSearchSpace, CoversAWrappersBaseListsAndEnums) {
  const PipelineConfig config = load("mssao.yaml");
  const SearchSpace space(config, {}, "--params");
  EXPECT_EQ(parameter(space, "base.radius").pass, "ao");
  EXPECT_TRUE(parameter(space, "base.radius").base);
  EXPECT_EQ(parameter(space, "weights.4").element, 4);
  const TuneParameter& combine = parameter(space, "combine");
  ASSERT_EQ(combine.choices, (std::vector<std::string>{"weighted", "hoang_low"}));
  EXPECT_EQ(combine.value_at(0.49), 0);
  EXPECT_EQ(combine.value_at(0.75), 1);
  EXPECT_EQ(parameter(space, "blur").choices.size(), 2u);
  const std::vector<double> start = space.unit_point(config);
  PipelineConfig changed = config;
  space.apply(start, changed);
  EXPECT_EQ(space.describe(start).substr(0, 38), "combine=weighted weights.0=1 weights.1");
  EXPECT_EQ(changed.passes[1].params.list("weights"), config.passes[1].params.list("weights"));
  EXPECT_EQ(changed.passes[1].base->params.number("radius"), 2);
}

TEST(TuneSearchSpace, ParamsRestrictItAndReachOtherPasses) {
  const std::vector<std::string> requested = {"samples", "blur.radius", "blur.mode"};
  const SearchSpace space(load("alchemy.yaml"), requested, "--params");
  ASSERT_EQ(space.size(), 3u);
  EXPECT_EQ(parameter(space, "blur.radius").pass, "blur");
  EXPECT_EQ(parameter(space, "blur.radius").type, ParamType::Int);
  EXPECT_EQ(space.touched_passes(), (std::vector<std::pair<std::string, bool>>{{"ao", false}, {"blur", false}}));
}

// The issue's guard: with default options tune searches neither a cost parameter (a count of
// samples, steps, slices or levels) nor a choice of backend, of any shipped config's technique.
TEST(TuneSearchSpace, ByDefaultLeavesCostParametersAndUntunableChoicesAlone) {
  int configs = 0;
  for (const char* folder : {"/configs", "/configs/bench/study"})
    for (const fs::directory_entry& entry : fs::directory_iterator(std::string(AOLAB_SOURCE_DIR) + folder)) {
      if (entry.path().extension() != ".yaml") continue;
      const PipelineConfig config = load_pipeline(entry.path(), {}, plugins(), builtin_scene_names());
      const SearchSpace space(config, {}, "--params");
      EXPECT_GT(space.size(), 0u) << entry.path();
      for (const TuneParameter& searched : space.parameters()) {
        const PassConfig& pass = config.passes[static_cast<std::size_t>(config.pass_index(searched.pass))];
        const ParamValues& values = searched.base ? pass.base->params : pass.params;
        const ParamInfo& info = values.plugin->params[searched.index];
        EXPECT_NE(info.role, ParamRole::Cost) << entry.path() << ": " << searched.name;
        EXPECT_TRUE(info.tunable) << entry.path() << ": " << searched.name;
      }
      ++configs;
    }
  EXPECT_GE(configs, 10);
  const std::vector<std::string> ue4 = names(SearchSpace(load("ue4.yaml"), {}, "--params"));
  EXPECT_EQ(ue4, (std::vector<std::string>{"radius", "intensity", "power", "bias", "jitter"}));
  const std::vector<std::string> mssao = names(SearchSpace(load("mssao.yaml"), {}, "--params"));
  for (const char* cost : {"levels", "base.samples", "base.levels", "base.normal"})
    EXPECT_EQ(std::count(mssao.begin(), mssao.end(), cost), 0) << cost;
}

TEST(TuneSearchSpace, NamedCostParametersAreSearchedButUntunableChoicesNever) {
  const std::vector<std::string> cost = {"samples", "sigma"};
  EXPECT_EQ(names(SearchSpace(load("alchemy.yaml"), cost, "--params")), cost);
  for (const std::string untunable : {"normal", "levels", "blend.mode"}) {
    const std::vector<std::string> requested = {untunable};
    try {
      const SearchSpace space(load("alchemy.yaml"), requested, "--params");
      FAIL() << "no error for " << untunable;
    } catch (const ConfigError& error) {
      EXPECT_EQ(std::string(error.what()), "--params: error: '" + untunable + "' is a choice of backend or precision, "
                                           "not a quality parameter: tune never searches it (set it with --set)");
    }
  }
}

TEST(TuneSearchSpace, AnUndeclaredParameterGetsADidYouMean) {
  const std::vector<std::string> requested = {"radus"};
  try {
    const SearchSpace space(load("alchemy.yaml"), requested, "--params");
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.substr(0, message.find(';')),
              "--params: error: no pass declares a parameter 'radus' (did you mean 'radius'?)");
    EXPECT_NE(message.find("; the parameters are radius, samples, sigma, beta, k, epsilon, levels, normal, "
                           "gbuffer.min_separation, blur.mode, blur.radius"),
              std::string::npos)
        << message;
  }
}

// A technique is what its plugin declares, a base technique or a wrapper: tint declares no radius.
TEST(TuneSearchSpace, TheAoPassIsTheFirstPassOfATechnique) {
  const std::string gbuffer = "output: {width: 32, height: 18}\nscene: plane\ncamera: {view: oblique}\npasses:\n"
                              "  - {name: gbuffer, plugin: gbuffer}\n";
  const fs::path tint = write_file(temp_dir() / "tint.yaml",
                                   gbuffer + "  - {name: ao, plugin: tint, inputs: {depth: gbuffer.depth}}\n");
  const std::vector<std::string> none_named;
  EXPECT_EQ(names(SearchSpace(load_pipeline(tint, {}, plugins(), builtin_scene_names()), none_named, "--params")),
            (std::vector<std::string>{"strength", "gain"}));
  const fs::path no_technique = write_file(temp_dir() / "gbuffer.yaml", gbuffer);
  try {
    const SearchSpace space(load_pipeline(no_technique, {}, plugins(), builtin_scene_names()), none_named, "--params");
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.message(), "no pass runs an AO technique (a plugin declaring base_technique or wraps_base) to tune");
  }
}

TEST(TuneSearch, TheLatinHypercubeFillsEverySliceAndRepeatsForASeed) {
  const std::vector<std::vector<double>> points = latin_hypercube(3, 8, 7);
  ASSERT_EQ(points.size(), 8u);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    std::vector<int> slices(8, 0);
    for (const std::vector<double>& point : points) ++slices[static_cast<std::size_t>(point[axis] * 8)];
    EXPECT_EQ(slices, std::vector<int>(8, 1)) << "axis " << axis;
  }
  EXPECT_EQ(latin_hypercube(3, 8, 7), points);
  EXPECT_NE(latin_hypercube(3, 8, 8), points);
}

TEST(TuneSearch, FindsTheMinimumOfASmoothFunctionWithinTheEvaluations) {
  SearchFunctions functions;
  int calls = 0;
  functions.key = [](std::span<const double> unit) { return std::to_string(unit[0]) + "," + std::to_string(unit[1]); };
  functions.evaluate = [&](std::span<const double> unit, const std::string& key) {
    ++calls;
    const double dx = unit[0] - 0.3, dy = unit[1] - 0.7;
    return SearchPoint{{}, key, dx * dx + dy * dy, unit[0] * 10};  // ms grows with x
  };
  const SearchSettings settings{40, 2.0, 1};  // within budget: x <= 0.2
  const std::vector<double> start = {0.9, 0.1};
  const std::vector<SearchPoint> points = run_search(start, settings, functions);
  EXPECT_LE(points.size(), 40u);
  EXPECT_EQ(calls, static_cast<int>(points.size()));  // each key evaluated once
  double best = 1e9;
  for (const SearchPoint& point : points)
    if (within_budget(point, settings)) best = std::min(best, point.error);
  EXPECT_LT(best, 0.01 + 1e-3);  // the constrained minimum: (0.2, 0.7), error 0.01
}

TEST(TuneSearch, WithoutABudgetFollowsACurvedValley) {
  SearchFunctions functions;
  functions.key = [](std::span<const double> unit) { return std::to_string(unit[0]) + "," + std::to_string(unit[1]); };
  functions.evaluate = [](std::span<const double> unit, const std::string& key) {
    const double along = 0.7 - unit[0], across = unit[1] - unit[0] * unit[0];  // Rosenbrock's, minimum at (0.7, 0.49)
    return SearchPoint{{}, key, along * along + 10 * across * across, 1};
  };
  const std::vector<SearchPoint> points = run_search(std::vector<double>{0.1, 0.9}, {60, std::nullopt, 1}, functions);
  double best = 1e9;
  for (const SearchPoint& point : points) best = std::min(best, point.error);
  EXPECT_LT(best, 1e-4);
}

// Rosenbrock's valley in four dimensions keeps a local search busy past any share of the evaluations.
TEST(TuneSearch, SeveralStartsShareTheEvaluationsLeft) {
  SearchFunctions functions;
  functions.key = [](std::span<const double> unit) {
    std::string key;
    for (const double x : unit) key += std::to_string(x) + ",";
    return key;
  };
  functions.evaluate = [](std::span<const double> unit, const std::string& key) {
    double error = 0;
    for (std::size_t i = 0; i + 1 < unit.size(); ++i) {
      const double along = 0.7 - unit[i], across = unit[i + 1] - unit[i] * unit[i];
      error += along * along + 10 * across * across;
    }
    return SearchPoint{{}, key, error, 1};
  };
  SearchSettings settings{61, std::nullopt, 1};
  settings.starts = 3;
  const std::vector<SearchPoint> points = run_search(std::vector<double>(4, 0.1), settings, functions);
  ASSERT_EQ(points.size(), 61u);
  // The start and 12 space-filling points, then 48 evaluations in three shares of 16: the second
  // local search begins at the second best of the first 13, within two initial steps (0.1) of it.
  std::vector<const SearchPoint*> first(13);
  for (std::size_t i = 0; i < first.size(); ++i) first[i] = &points[i];
  std::stable_sort(first.begin(), first.end(), [](const SearchPoint* a, const SearchPoint* b) { return a->error < b->error; });
  for (const std::size_t begin : {29u, 45u}) {
    const SearchPoint& from = *first[begin == 29 ? 1 : 2];
    double distance = 0;
    for (std::size_t axis = 0; axis < 4; ++axis)
      distance = std::max(distance, std::abs(points[begin].unit[axis] - from.unit[axis]));
    EXPECT_LE(distance, 0.2 + 1e-9) << "evaluation " << begin;  // BOBYQA may first move a start off a bound
  }
}

class TuneRun : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("AOLAB_CACHE_DIR", temp_dir().c_str(), 1);
    // A deliberately bad start: 20 times the reference's radius and 8 times the occlusion, far too dark.
    config_ = write_file(temp_dir() / "bad.yaml",
                         "output: {width: 80, height: 45}\nscene: forge\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n"
                         "  - {name: ao, plugin: alchemy, params: {radius: 20, samples: 4, sigma: 8}, "
                         "inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}\n");
  }
  CommandResult tune(const fs::path& out, const std::string& extra) {
    return run_cli("tune " + config_.string() + " --view front --reference-radius 1 --rays 16 --params radius,sigma" +
                   " --out " + out.string() + " " + extra);
  }
  fs::path config_;
};

int line_count(const fs::path& file) {
  std::ifstream in(file);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

TEST_F(TuneRun, TenEvaluationsLowerTheErrorOfABadStartAndResume) {
  const fs::path out = temp_dir() / "tune";
  const CommandResult first = tune(out, "--evaluations 6 --no-chart");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_EQ(line_count(out / "evaluations.jsonl"), 6);
  const CommandResult resumed = tune(out, "--evaluations 10");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("(10 evaluations, 6 from the folder"), std::string::npos) << resumed.output;
  EXPECT_EQ(line_count(out / "evaluations.jsonl"), 10);
  EXPECT_TRUE(fs::is_regular_file(out / "search.png")) << resumed.output;
  const CommandResult replayed = tune(out, "--evaluations 10 --no-chart");  // nothing left to render
  EXPECT_NE(replayed.output.find("(10 evaluations, 10 from the folder"), std::string::npos) << replayed.output;
  EXPECT_EQ(line_count(out / "evaluations.jsonl"), 10);
  const std::string tuned_line = resumed.output.substr(resumed.output.find("tuned: "));
  EXPECT_EQ(replayed.output.substr(replayed.output.find("tuned: "), 60), tuned_line.substr(0, 60));

  const Json report = read_json_file(out / "tune.json");
  const double before = report.at("before").at("error").get<double>(), after = report.at("after").at("error").get<double>();
  EXPECT_GT(before, 0.5) << "the start is not bad enough";
  EXPECT_LT(after, 0.5 * before);
  EXPECT_EQ(report.at("before").at("views").at(0).at("view"), "forge/front");
  const YAML::Node tuned = YAML::LoadFile((out / "tuned.yaml").string());
  EXPECT_LT(tuned["passes"][1]["params"]["sigma"].as<double>(), 2);
  std::ifstream yaml(out / "tuned.yaml");
  std::string comment;
  std::getline(yaml, comment);
  EXPECT_EQ(comment.substr(0, 22), "# tuned by aolab tune ");
  EXPECT_NE(comment.find("against the reference at r 1 m over forge/front at 80x45"), std::string::npos) << comment;

  const CommandResult other = tune(out, "--evaluations 10 --metric mae --no-chart");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.output.find("sweep.json: error: this folder holds sweep 'tune bad'"), std::string::npos) << other.output;
}

TEST_F(TuneRun, DefaultOptionsNeverChangeTheSampleCountOrTheNormalSource) {
  const fs::path out = temp_dir() / "defaults";
  const CommandResult result = run_cli("tune " + config_.string() + " --view front --reference-radius 1 --rays 16 " +
                                       "--set ao.params.normal=depth --evaluations 4 --no-chart --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::ifstream evaluations(out / "evaluations.jsonl");
  int rows = 0;
  for (std::string line; std::getline(evaluations, line); ++rows) {
    const std::string params = ResultRow::from_json_line(line).text("params");
    EXPECT_TRUE(params.starts_with("radius=")) << params;
    for (const char* untouched : {"samples=", "levels=", "normal="})
      EXPECT_EQ(params.find(untouched), std::string::npos) << params;
  }
  EXPECT_EQ(rows, 4);
  const YAML::Node tuned = YAML::LoadFile((out / "tuned.yaml").string());
  EXPECT_EQ(tuned["passes"][1]["params"]["samples"].as<int>(), 4);
  EXPECT_EQ(tuned["passes"][1]["params"]["normal"].as<std::string>(), "depth");
}

TEST_F(TuneRun, WithoutViewsFitsTheTuningSetAndValidatesOnTheValidationSet) {
  const fs::path out = temp_dir() / "sets";
  // The default scene has no views: the config's camera frames it.
  const CommandResult result = run_cli("tune " + config_.string() + " --reference-radius 1 --rays 16 --params radius,sigma" +
                                       " --set 'camera={eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50}'" +
                                       " --objective worst --evaluations 3 --no-chart --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Json report = read_json_file(out / "tune.json");
  std::vector<std::string> tuned, validated;
  double worst = 0;
  for (const Json& view : report.at("before").at("views")) {
    tuned.push_back(view.at("view"));
    worst = std::max(worst, view.at("error").at("rmse").get<double>());
  }
  for (const Json& view : report.at("before").at("validation")) validated.push_back(view.at("view"));
  EXPECT_EQ(tuned, (std::vector<std::string>{"default/camera", "forge/front", "creature/three_quarter", "village/street"}));
  EXPECT_EQ(validated, (std::vector<std::string>{"forge/anvil", "creature/back", "village/aerial", "bunny/profile"}));
  EXPECT_DOUBLE_EQ(report.at("before").at("error").get<double>(), worst);
  std::ifstream yaml(out / "tuned.yaml");
  std::string comment;
  std::getline(yaml, comment);
  EXPECT_NE(comment.find(": worst-view rmse "), std::string::npos) << comment;
}

// Alchemy's radius (0.01-100 m, log scale) and sigma (0-10) in the unit cube.
double squared_distance_from_defaults(const std::string& params) {
  const double radius = std::stod(params.substr(params.find("radius=") + 7));
  const double sigma = std::stod(params.substr(params.find("sigma=") + 6));
  const double radius_unit = std::log(radius / 0.01) / std::log(100 / 0.01), sigma_unit = sigma / 10;
  const double radius_default = std::log(1 / 0.01) / std::log(100 / 0.01), sigma_default = 0.1;
  return std::pow(radius_unit - radius_default, 2) + std::pow(sigma_unit - sigma_default, 2);
}

TEST_F(TuneRun, AHeavyPriorChoosesTheSettingNearestTheDefaults) {
  const fs::path out = temp_dir() / "prior";
  const CommandResult result = tune(out, "--prior 1000 --evaluations 7 --no-chart");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::ifstream evaluations(out / "evaluations.jsonl");
  std::string nearest;
  for (std::string line; std::getline(evaluations, line);) {
    const std::string params = ResultRow::from_json_line(line).text("params");
    if (nearest.empty() || squared_distance_from_defaults(params) < squared_distance_from_defaults(nearest))
      nearest = params;
  }
  EXPECT_EQ(read_json_file(out / "tune.json").at("after").at("params").get<std::string>(), nearest);
}

TEST_F(TuneRun, ABudgetNoPointMeetsNamesTheCheapest) {
  const CommandResult result = tune(temp_dir() / "tight", "--evaluations 10 --no-chart --budget-ms 0.001");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("--budget-ms 0.001: error: no evaluated point fits the budget: the cheapest, radius="),
            std::string::npos)
      << result.output;
}

TEST_F(TuneRun, BadOptionsStopBeforeAnyWork) {
  EXPECT_TRUE(run_cli("tune --help").output.starts_with("usage: aolab tune CONFIG --reference-radius R"));
  EXPECT_TRUE(run_cli("recommend --help").output.starts_with("usage: aolab recommend --budget-ms B"));
  const CommandResult no_radius = run_cli("tune " + config_.string());
  EXPECT_EQ(no_radius.exit_code, 2);
  EXPECT_NE(no_radius.output.find("'tune' needs --reference-radius R"), std::string::npos) << no_radius.output;
  const CommandResult metric = run_cli("tune " + config_.string() + " --reference-radius 1 --metric psnr");
  EXPECT_EQ(metric.exit_code, 2);
  EXPECT_NE(metric.output.find("--metric: unknown metric 'psnr'"), std::string::npos) << metric.output;
  const CommandResult params = run_cli("tune " + config_.string() + " --reference-radius 1 --params blur.radius");
  EXPECT_EQ(params.exit_code, 2);
  EXPECT_NE(params.output.find("--params: error: no pass declares a parameter 'blur.radius'"), std::string::npos)
      << params.output;
  // The config places its camera at forge's first view: the tuning set's default scene has none.
  const fs::path out = temp_dir() / "no_camera";
  const CommandResult no_camera = run_cli("tune " + config_.string() + " --reference-radius 1 --out " + out.string());
  EXPECT_EQ(no_camera.exit_code, 2);
  EXPECT_EQ(no_camera.output, "aolab: " + config_.string() + " gives no camera for tune's view default/camera, scene "
                              "default through the config's camera (the scene has no views): add a camera to the "
                              "config, or name the views to tune on with --scene SCENE --view VIEW\n");
  EXPECT_FALSE(fs::exists(out));
}

void add_row(std::ofstream& out, const std::string& technique, const std::string& params, double error, double ao_ms,
             double blur_ms, const std::string& view, const std::string& metric = "rmse") {
  ResultRow row;
  row.set("key", technique + params + view);
  row.set("technique", technique);
  row.set("params", params);
  row.set("width", 1920);
  row.set("height", 1080);
  row.set("radius", 1.0);
  row.set("ao_pass", "ao");
  row.set("final_ao", "blur");
  row.set("ao.wall_ms.median", ao_ms);
  row.set("blur.wall_ms.median", blur_ms);
  row.set("err.blur." + metric, error);
  out << row.json_line() << "\n";
}

TEST(Recommend, PrintsTheMostAccurateSettingWithinTheBudget) {
  const fs::path folder = temp_dir();
  {
    std::ofstream out(folder / "results.jsonl");
    add_row(out, "alchemy", "ao.samples=8", 0.12, 20, 5, "a");
    add_row(out, "alchemy", "ao.samples=8", 0.10, 24, 5, "b");  // mean 0.11 in 27 ms
    add_row(out, "alchemy", "ao.samples=32", 0.08, 80, 5, "a");
    add_row(out, "ue4", "", 0.13, 8, 5, "a");
  }
  const CommandResult result = run_cli("recommend --budget-ms 50 " + folder.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output, "within 50 ms: alchemy (ao.samples=8), rmse 0.1100 in 27.00 ms at 1920x1080, r 1 m "
                           "(the most accurate of 3 settings in " + folder.string() + ")\n");
  const CommandResult tight = run_cli("recommend --budget-ms 5 " + folder.string());
  EXPECT_EQ(tight.exit_code, 2);
  EXPECT_NE(tight.output.find("--budget-ms 5: nothing in " + folder.string() + " fits: the cheapest is ue4, rmse "
                              "0.1300 in 13.00 ms"),
            std::string::npos)
      << tight.output;
  EXPECT_EQ(run_cli("recommend --budget-ms 5 " + temp_dir().string()).exit_code, 2);
}

TEST(Recommend, RanksTheWayTheMetricIsBetter) {
  const fs::path folder = temp_dir();
  {
    std::ofstream out(folder / "results.jsonl");
    add_row(out, "alchemy", "", 0.90, 20, 5, "a", "ssim");
    add_row(out, "ue4", "", 0.80, 8, 5, "a", "ssim");
    add_row(out, "hbao", "", 0.95, 80, 5, "a", "ssim");  // over the budget
    add_row(out, "alchemy", "", 0.02, 20, 5, "a", "bias");
    add_row(out, "ue4", "", -0.05, 8, 5, "a", "bias");
  }
  const CommandResult ssim = run_cli("recommend --budget-ms 50 --metric ssim " + folder.string());
  EXPECT_EQ(ssim.exit_code, 0) << ssim.output;
  EXPECT_TRUE(ssim.output.starts_with("within 50 ms: alchemy, ssim 0.9000 in 25.00 ms")) << ssim.output;
  const CommandResult bias = run_cli("recommend --budget-ms 50 --metric bias " + folder.string());
  EXPECT_EQ(bias.exit_code, 0) << bias.output;
  EXPECT_TRUE(bias.output.starts_with("within 50 ms: alchemy, bias 0.0200 in 25.00 ms")) << bias.output;
  const CommandResult describes = run_cli("recommend --budget-ms 50 --metric fit_gain " + folder.string());
  EXPECT_EQ(describes.exit_code, 2);
  EXPECT_TRUE(contains(describes.output, "aolab: --metric: unknown metric 'fit_gain': expected one of rmse, mae"))
      << describes.output;
}

}  // namespace
}  // namespace aolab::test
