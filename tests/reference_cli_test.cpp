// `aolab reference` and `aolab run --reference`, run as a user would.
#include "image/image.hpp"
#include "io/json.hpp"
#include "metrics/error_metrics.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = std::string(AOLAB_SOURCE_DIR) + "/configs/bench/study/alchemy.yaml";  // r 1 m
const std::string kSmall = " --size 64x36 --rays 32";

// Each test gets a cache of its own, which the CLI it starts inherits.
class ReferenceCli : public ::testing::Test {
 protected:
  void SetUp() override { setenv("AOLAB_CACHE_DIR", temp_dir().c_str(), 1); }
  void TearDown() override { unsetenv("AOLAB_CACHE_DIR"); }
};

TEST_F(ReferenceCli, WritesTheReferenceItsDepthAndCameraThenHitsTheCache) {
  const fs::path out = temp_dir();
  const CommandResult first = run_cli("reference " + kConfig + kSmall + " --out " + out.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("reference: 64x36, 32 rays of 1 m per pixel, falloff none"), std::string::npos)
      << first.output;
  EXPECT_NE(first.output.find(" s (BVH build "), std::string::npos) << first.output;
  EXPECT_NE(first.output.find(" s), "), std::string::npos) << first.output;
  EXPECT_NE(first.output.find(" M rays/s after it"), std::string::npos) << first.output;
  for (const char* file : {"reference.pfm", "reference.png", "depth.pfm", "camera.json"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  const Image reference = read_pfm(out / "reference.pfm");
  EXPECT_EQ(reference.width, 64);
  EXPECT_EQ(reference.height, 36);
  const Stats stats = channel_stats(reference);
  EXPECT_EQ(stats.min, kNoGeometry);  // the config's camera sees sky
  EXPECT_LT(stats.max, 1.0001f);

  const fs::path again = temp_dir();
  const CommandResult second = run_cli("reference " + kConfig + kSmall + " --out " + again.string());
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("reference: cache hit"), std::string::npos) << second.output;
  EXPECT_EQ(read_pfm(again / "reference.pfm").pixels, reference.pixels);
}

TEST_F(ReferenceCli, RunWithReferenceReportsTheSameErrorsAsCompare) {
  const fs::path reference_dir = temp_dir(), run_dir = temp_dir();
  ASSERT_EQ(run_cli("reference " + kConfig + kSmall + " --out " + reference_dir.string()).exit_code, 0);
  const CommandResult run =
      run_cli("run " + kConfig + kSmall + " --reference --frames 1 --warmup 0 --dump --out " + run_dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("accuracy against the reference (32 rays of 1 m, falloff none, cached)"), std::string::npos)
      << run.output;

  const Json accuracy = read_json_file(run_dir / "timings.json").at("accuracy");
  ASSERT_TRUE(accuracy.is_object());
  EXPECT_EQ(accuracy.at("reference_rays"), 32);
  ASSERT_EQ(accuracy.at("ao").size(), 2u);  // the AO pass and the blurred AO
  EXPECT_EQ(accuracy.at("ao").at(0).at("pass"), "ao");
  EXPECT_EQ(accuracy.at("ao").at(1).at("pass"), "blur");
  EXPECT_GT(accuracy.at("final_vs_no_ao").at("ignore_nothing_percent").get<double>(), 1.0);

  const CommandResult compared = run_cli("compare " + (reference_dir / "reference.pfm").string() + " " +
                                         (run_dir / "ao.ao.pfm").string() + " --json");
  ASSERT_EQ(compared.exit_code, 0) << compared.output;
  const Json alone = parse_json(compared.output.substr(compared.output.find('{'))).at("ao").at("all");
  const Json& in_run = accuracy.at("ao").at(0).at("error").at("all");
  EXPECT_GT(in_run.at("rmse").get<double>(), 0.005);
  EXPECT_DOUBLE_EQ(in_run.at("rmse").get<double>(), alone.at("rmse").get<double>());
  EXPECT_DOUBLE_EQ(in_run.at("ssim").get<double>(), alone.at("ssim").get<double>());
  EXPECT_EQ(in_run.at("pixels"), alone.at("pixels"));
}

TEST_F(ReferenceCli, BadOptionsAreOneLineWithExitCode2) {
  const CommandResult falloff = run_cli("reference " + kConfig + " --falloff cubic");
  EXPECT_EQ(falloff.exit_code, 2);
  EXPECT_NE(falloff.output.find("--falloff: unknown falloff 'cubic' (expected none, linear, quadratic or smooth)"),
            std::string::npos)
      << falloff.output;
  const CommandResult rays = run_cli("reference " + kConfig + " --rays 0");
  EXPECT_EQ(rays.exit_code, 2);
  EXPECT_NE(rays.output.find("--rays expects an integer from 1 to 1048576, got '0'"), std::string::npos) << rays.output;
  const CommandResult without = run_cli("run " + kConfig + " --rays 64");
  EXPECT_EQ(without.exit_code, 2);
  EXPECT_NE(without.output.find("add --reference"), std::string::npos) << without.output;
}

TEST_F(ReferenceCli, TheScreenSpaceLimitIsAskedFor) {
  const std::filesystem::path out = temp_dir();
  const std::string run = "run " + kConfig + kSmall + " --reference --frames 1 --warmup 0 --out " + out.string();
  const CommandResult plain = run_cli(run);
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_EQ(plain.output.find("screen-space limit"), std::string::npos) << plain.output;
  EXPECT_FALSE(read_json_file(out / "timings.json").at("accuracy").contains("screen_space_limit"));

  const CommandResult with_limit = run_cli(run + " --limit");
  ASSERT_EQ(with_limit.exit_code, 0) << with_limit.output;
  EXPECT_NE(with_limit.output.find("rmse vs limit"), std::string::npos) << with_limit.output;
  EXPECT_TRUE(read_json_file(out / "timings.json").at("accuracy").at("screen_space_limit").is_object());

  const CommandResult alone = run_cli("run " + kConfig + " --limit");
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.output.find("--limit and --no-cache set up the reference: add --reference"), std::string::npos)
      << alone.output;
}

TEST_F(ReferenceCli, TheTwoLayerLimitIsNamedInTheAccuracyReport) {
  const fs::path out = temp_dir();
  const CommandResult result = run_cli("run " + kConfig + kSmall + " --reference --limit --layers 2 --thickness 0.5 "
                                       "--frames 1 --warmup 0 --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("two-layer screen-space limit: 64x36"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("the screen-space limit (2 layers, second 0.3 m behind, thickness 0.5 m)"), std::string::npos)
      << result.output;
  const Json limit = read_json_file(out / "timings.json").at("accuracy").at("screen_space_limit");
  EXPECT_EQ(limit.at("layers"), 2);
  EXPECT_NEAR(limit.at("min_separation_m").get<double>(), 0.3, 1e-6);
}

TEST_F(ReferenceCli, BadLayersAreOneLineErrors) {
  const std::string reference = "reference " + kConfig + kSmall;
  const auto expect_error = [](const std::string& arguments, const std::string& message) {
    const CommandResult result = run_cli(arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments;
    EXPECT_EQ(result.output, "aolab: " + message + "\n") << arguments;
  };
  expect_error(reference + " --screen-space --layers 3", "--layers expects an integer from 1 to 2, got '3'");
  expect_error(reference + " --screen-space --layers two", "--layers expects an integer from 1 to 2, got 'two'");
  expect_error(reference + " --layers 2 --thickness 0.5", "--layers sets the screen-space limit's layers: add --screen-space");
  expect_error(reference + " --screen-space --layers 2",
               "--layers 2 needs a finite --thickness: with an infinite one the first layer hides everything behind it, "
               "and two layers are one");
  expect_error("run " + kConfig + " --reference --layers 2 --thickness 0.5",
               "--layers sets the screen-space limit's layers: add --limit");
}

// The test plugin depth_only computes AO with no radius at all.
TEST_F(ReferenceCli, APipelineWithoutARadiusNeedsOne) {
  setenv("AOLAB_PLUGIN_PATH", AOLAB_TEST_PLUGIN_DIR, 1);
  setenv("AOLAB_SHADER_PATH", AOLAB_SOURCE_DIR "/tests/plugins", 1);  // as every test process has it
  const fs::path config = write_file(temp_dir() / "depth.yaml",
                                     "output: {width: 32, height: 32}\n"
                                     "camera: {eye: [0, 2, 4], target: [0, 0, 0], fov_y_deg: 60}\n"
                                     "passes:\n  - {name: gbuffer, plugin: gbuffer}\n"
                                     "  - {name: ao, plugin: depth_only, inputs: {depth: gbuffer.depth}}\n");
  const CommandResult result = run_cli("reference " + config.string());
  const CommandResult given = run_cli("reference " + config.string() + " --radius 0.5 --rays 8 --out " + temp_dir().string());
  unsetenv("AOLAB_PLUGIN_PATH");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find(config.string() + ": no pass declares an AO radius (a parameter of role radius); give the reference's with --radius R"),
            std::string::npos)
      << result.output;
  EXPECT_EQ(given.exit_code, 0) << given.output;
  EXPECT_NE(given.output.find("8 rays of 0.5 m"), std::string::npos) << given.output;
}

}  // namespace
}  // namespace aolab::test
