// Sweep files: what a sweep expands to, and the one located line each kind of mistake gets before
// anything renders.
#include "bench/bench_run.hpp"
#include "bench/sweep_file.hpp"
#include "io/config_error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kTechniques = "techniques: {alchemy: " AOLAB_SOURCE_DIR "/configs/alchemy.yaml, sao: " AOLAB_SOURCE_DIR
                                "/configs/sao.yaml}\n";

fs::path sweep_file(const std::string& text) { return write_file(temp_dir() / "sweep.yaml", text); }

BenchPlan plan(const std::string& text) { return plan_bench(sweep_file(text), {}, false, plugins()); }

// The message plan_bench throws for the sweep, with the file's path cut to its name.
std::string error_of(const std::string& text) {
  const fs::path file = sweep_file(text);
  try {
    plan_bench(file, {}, false, plugins());
  } catch (const ConfigError& error) {
    std::string message = error.what();
    if (message.starts_with(file.string())) message.replace(0, file.string().size(), "sweep.yaml");
    return message;
  }
  return "no error";
}

std::vector<std::string> keys(const BenchPlan& plan) {
  std::vector<std::string> result;
  for (const Combination& c : plan.combinations) result.push_back(c.key);
  return result;
}

TEST(BenchSweep, ExpandsTechniquesThenViewsThenSizesThenTheGrid) {
  const BenchPlan p = plan(kTechniques +
                           "series:\n"
                           "  - name: grid\n"
                           "    scenes: {forge: [front, anvil]}\n"
                           "    sizes: [64x36, 32x18]\n"
                           "    grid: {ao.samples: [4, 8], ao.radius: {from: 0.5, to: 1.0, step: 0.5}}\n");
  ASSERT_EQ(p.combinations.size(), 2u * 2 * 2 * 2 * 2);
  EXPECT_EQ(p.configs.size(), p.combinations.size());
  const std::vector<std::string> k = keys(p);
  EXPECT_EQ(k[0], "alchemy|forge|front|64x36|ao.radius=0.5,ao.samples=4");
  EXPECT_EQ(k[1], "alchemy|forge|front|64x36|ao.radius=1,ao.samples=4");
  EXPECT_EQ(k[2], "alchemy|forge|front|64x36|ao.radius=0.5,ao.samples=8");
  EXPECT_EQ(k[4], "alchemy|forge|front|32x18|ao.radius=0.5,ao.samples=4");
  EXPECT_EQ(k[8], "alchemy|forge|anvil|64x36|ao.radius=0.5,ao.samples=4");
  EXPECT_EQ(k[16], "sao|forge|front|64x36|ao.radius=0.5,ao.samples=4");
  for (int i = 0; i < 32; ++i) EXPECT_EQ(p.combinations[i].index, i);
  // Images for the first combination of each technique, view and size.
  EXPECT_EQ(std::count_if(p.combinations.begin(), p.combinations.end(), [](const Combination& c) { return c.saves_images; }), 8);
  EXPECT_TRUE(p.combinations[4].saves_images);
  EXPECT_FALSE(p.combinations[5].saves_images);
  // The overrides reached the validated pipelines.
  EXPECT_EQ(p.configs[3].width, 64);
  EXPECT_EQ(p.configs[3].scene, "forge");
  EXPECT_EQ(p.configs[3].passes[1].params.integer("samples"), 8);
  EXPECT_FLOAT_EQ(p.configs[3].passes[1].params.real("radius"), 1.0f);
  EXPECT_EQ(p.identity.combinations, 32);
  EXPECT_EQ(p.identity.shard, "all");
}

TEST(BenchSweep, ACombinationTwoSeriesAskForIsRenderedOnce) {
  const BenchPlan p = plan(kTechniques +
                           "series:\n"
                           "  - {name: a, techniques: [sao], scenes: {forge: [front]}, sizes: [64x36], grid: {ao.samples: [8, 16]}}\n"
                           "  - {name: b, techniques: [sao], scenes: {forge: [front]}, sizes: [64x36], grid: {ao.samples: [8.0]}}\n");
  ASSERT_EQ(keys(p), (std::vector<std::string>{"sao|forge|front|64x36|ao.samples=8", "sao|forge|front|64x36|ao.samples=16"}));
  EXPECT_EQ(p.combinations[0].series, (std::vector<std::string>{"a", "b"}));
}

TEST(BenchSweep, SceneFilesAreRelativeToTheSweepFile) {
  const fs::path sweep = sweep_file(kTechniques + "series: [{name: a, techniques: [sao], scenes: {scenes/yard.yaml: []}, sizes: [64x36]}]\n");
  fs::create_directories(sweep.parent_path() / "scenes");
  fs::copy_file(AOLAB_SOURCE_DIR "/assets/scenes/courtyard.yaml", sweep.parent_path() / "scenes/yard.yaml");
  const BenchPlan p = plan_bench(sweep, {}, false, plugins());
  EXPECT_EQ(p.configs[0].scene, (sweep.parent_path() / "scenes/yard.yaml").string());
  EXPECT_EQ(p.combinations[0].view, "");
  EXPECT_EQ(image_set_name(p.combinations[0]), "yard-camera-64x36");
}

TEST(BenchSweep, TheHashFollowsValuesNotComments) {
  const std::string text = kTechniques + "series: [{name: a, scenes: {forge: [front]}, sizes: [64x36]}]\n";
  const std::string hash = plan(text).identity.hash;
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(plan("# a comment\n" + text).identity.hash, hash);
  EXPECT_NE(plan("frames: 4\n" + text).identity.hash, hash);
  EXPECT_NE(plan("reference: {radius: 1}\n" + text).identity.hash, hash);
  EXPECT_NE(plan(kTechniques + "series: [{name: a, scenes: {forge: [anvil]}, sizes: [64x36]}]\n").identity.hash, hash);
}

TEST(BenchSweep, QuickShrinksSizesFramesAndRays) {
  const fs::path file = sweep_file(kTechniques + "reference: {rays: 256}\nseries: [{name: a, scenes: {forge: [front]}, sizes: [1920x1080]}]\n");
  const BenchPlan p = plan_bench(file, {}, true, plugins());
  EXPECT_EQ(p.sweep.name, "sweep-quick");
  EXPECT_EQ(p.sweep.frames, 1);
  EXPECT_EQ(p.sweep.warmup, 1);
  EXPECT_EQ(p.sweep.reference.rays, 16);
  EXPECT_EQ(p.configs[0].width, 240);
  EXPECT_EQ(p.configs[0].height, 135);
}

TEST(BenchSweep, ReadsTheStabilityMeasures) {
  const std::string series = "series: [{name: a, scenes: {forge: [front]}, sizes: [64x36]}]\n";
  const Sweep listed = load_sweep(sweep_file(kTechniques + "stability: [jitter, orbit]\n" + series));
  EXPECT_EQ(listed.stability.measures, (std::vector<std::string>{"jitter", "orbit"}));
  EXPECT_EQ(listed.stability.frames, 16);
  const Sweep framed = load_sweep(sweep_file(kTechniques + "stability: {measures: [orbit], frames: 4}\n" + series));
  EXPECT_EQ(framed.stability.frames, 4);
  EXPECT_EQ(error_of(kTechniques + "stability: [jiter]\n" + series),
            "sweep.yaml:2:13: error: unknown stability measure 'jiter' (did you mean 'jitter'?); the measures are "
            "jitter, orbit");
  EXPECT_EQ(error_of(kTechniques + "stability: {measures: [jitter], frames: 1}\n" + series),
            "sweep.yaml:2:41: error: stability.frames = 1 is out of range [2, 1000]");
}

TEST(BenchSweep, ReadsTheLimitsThicknessAndLayers) {
  const std::string series = "series: [{name: a, scenes: {forge: [front]}, sizes: [64x36]}]\n";
  const Sweep two = load_sweep(sweep_file(kTechniques + "reference: {limit: true, limit_thickness: 0.35, limit_layers: 2}\n" + series));
  EXPECT_TRUE(two.reference.screen_space_limit);
  EXPECT_EQ(two.reference.limit_thickness, 0.35f);
  EXPECT_EQ(two.reference.limit_layers, 2);
  const Sweep one = load_sweep(sweep_file(kTechniques + "reference: {limit: true}\n" + series));
  EXPECT_TRUE(std::isinf(one.reference.limit_thickness));
  EXPECT_EQ(one.reference.limit_layers, 1);
  EXPECT_NE(plan(kTechniques + "reference: {limit: true, limit_thickness: 0.35, limit_layers: 2}\n" + series).identity.hash,
            plan(kTechniques + "reference: {limit: true, limit_thickness: 0.35}\n" + series).identity.hash);
  EXPECT_EQ(error_of(kTechniques + "reference: {limit: true, limit_layers: 2}\n" + series),
            "sweep.yaml:2:40: error: limit_layers 2 needs a finite limit_thickness (with an infinite one two layers are one)");
  EXPECT_EQ(error_of(kTechniques + "reference: {limit: true, limit_thickness: 0.3, limit_layers: 3}\n" + series),
            "sweep.yaml:2:62: error: reference.limit_layers = 3 is out of range [1, 2]");
  EXPECT_EQ(error_of(kTechniques + "reference: {limit_layers: 2}\n" + series),
            "sweep.yaml:2:27: error: limit_layers sets up the screen-space limit: add limit: true");
}

TEST(BenchSweep, EachMistakeIsOneLocatedLine) {
  const std::string series = "series: [{name: a, scenes: {forge: [front]}, sizes: [64x36]}]\n";
  EXPECT_EQ(error_of("frame: 3\n" + kTechniques + series),
            "sweep.yaml:1:1: error: unknown key 'frame' (did you mean 'frames'?)");
  EXPECT_EQ(error_of(kTechniques + "series: [{name: a, scenes: {forge: [front]}, sizes: [64by36]}]\n"),
            "sweep.yaml:2:54: error: series[0].sizes[0] must be WIDTHxHEIGHT with each from 1 to 16384 (e.g. "
            "1920x1080), got '64by36'");
  const std::string missing = error_of("techniques: {alchemy: no/such.yaml}\n" + series);
  EXPECT_EQ(missing.substr(0, 60), "sweep.yaml:1:23: error: techniques.alchemy: no config file /") << missing;
  EXPECT_TRUE(missing.ends_with("/no/such.yaml")) << missing;
  EXPECT_EQ(error_of(kTechniques + "series: [{name: a, techniques: [alchemi], scenes: {forge: [front]}, sizes: [64x36]}]\n"),
            "sweep.yaml:2:33: error: unknown technique 'alchemi' (did you mean 'alchemy'?); the sweep's techniques are "
            "alchemy, sao");
  EXPECT_EQ(error_of(kTechniques + "reference: {rays: 0}\n" + series).substr(0, 30), "sweep.yaml:2:19: error: refere");
  EXPECT_EQ(error_of(kTechniques + "reference: {radius: 0}\n" + series),
            "sweep.yaml:2:21: error: reference.radius = 0 is out of range [0.001, 1000] m");
  EXPECT_EQ(error_of(kTechniques + series + "series: []\n"), "sweep.yaml:3:1: error: duplicate key 'series'");
  EXPECT_EQ(error_of(kTechniques + "series: [{name: a, scenes: {forge: [front]}, sizes: [64x36]}, "
                                   "{name: a, scenes: {forge: [front]}, sizes: [64x36]}]\n"),
            "sweep.yaml:2:70: error: duplicate series name 'a'");
}

// Whether a technique takes a value is load_pipeline's to say; the sweep file's line is where.
TEST(BenchSweep, ValuesAreValidatedThroughTheTechniquesConfig) {
  const std::string head = kTechniques + "series:\n  - name: a\n    scenes: {forge: [front]}\n    sizes: [64x36]\n";
  const std::string wrong_name = error_of(head + "    grid: {ao.smaples: [4]}\n");
  EXPECT_EQ(wrong_name.substr(0, 51), "sweep.yaml:6:25: error: technique 'alchemy': unknow") << wrong_name;
  EXPECT_NE(wrong_name.find("did you mean 'samples'?"), std::string::npos) << wrong_name;
  const std::string out_of_range = error_of(head + "    grid: {ao.samples: [4, 500]}\n");
  EXPECT_EQ(out_of_range.substr(0, 44), "sweep.yaml:6:28: error: technique 'alchemy':") << out_of_range;
  EXPECT_NE(out_of_range.find("500"), std::string::npos) << out_of_range;
  const std::string wrong_view = error_of(kTechniques + "series: [{name: a, scenes: {forge: [frnt]}, sizes: [64x36]}]\n");
  EXPECT_EQ(wrong_view.substr(0, 73), "sweep.yaml:2:37: error: technique 'alchemy': unknown view 'frnt' of scene") << wrong_view;
  const std::string wrong_scene = error_of(kTechniques + "series: [{name: a, scenes: {frge: [front]}, sizes: [64x36]}]\n");
  EXPECT_EQ(wrong_scene.substr(0, 58), "sweep.yaml:2:29: error: technique 'alchemy': unknown scene") << wrong_scene;
}

// The sweeps the project ships plan without an error, so that a renamed parameter or config fails
// here rather than at the start of a long run.
TEST(BenchSweep, TheShippedSweepsPlan) {
  for (const fs::directory_entry& entry : fs::directory_iterator(AOLAB_SOURCE_DIR "/configs/bench")) {
    if (entry.path().extension() == ".yaml") {
      EXPECT_NO_THROW(plan_bench(entry.path(), {}, false, plugins())) << entry.path();
    }
  }
  const BenchPlan stability = plan_bench(AOLAB_SOURCE_DIR "/configs/bench/stability.yaml", {}, false, plugins());
  EXPECT_EQ(stability.sweep.stability.measures, (std::vector<std::string>{"jitter", "orbit"}));
  EXPECT_EQ(stability.combinations.size(), 24u);
}

TEST(BenchSweep, TheCommandExitsWithCode2AndOneLine) {
  const fs::path file = sweep_file("frame: 3\n" + kTechniques);
  const fs::path out = temp_dir() / "out";
  const CommandResult result = run_cli("bench " + file.string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, file.string() + ":1:1: error: unknown key 'frame' (did you mean 'frames'?)\n");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run_cli("bench " + file.string() + " --shard 3/2").exit_code, 2);
}

}  // namespace
}  // namespace aolab::test
