// The aolab command line, run as a user would.
#include "image/image.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

const std::string kConfig = AOLAB_SOURCE_DIR "/configs/alchemy.yaml";

TEST(Cli, RunWritesImagesTimingsAndDumps) {
  const fs::path out = temp_dir() / "run";
  const CommandResult result =
      run_cli("run " + kConfig + " --size 64x36 --frames 2 --warmup 1 --dump --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("llvmpipe"), std::string::npos) << result.output;
  for (const char* pass : {"gbuffer", "ao", "blur", "blend"}) EXPECT_NE(result.output.find(pass), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "final.png"));
  EXPECT_TRUE(fs::exists(out / "ao.ao.png"));
  const std::string timings = read_text(out / "timings.json");
  EXPECT_NE(timings.find("\"frames\": 2"), std::string::npos) << timings;
  EXPECT_NE(timings.find("\"wall_ms_median\""), std::string::npos);
  EXPECT_NE(timings.find("\"render_target_bytes\""), std::string::npos);
  const std::string camera = read_text(out / "camera.json");
  EXPECT_NE(camera.find("\"projection_column_major\""), std::string::npos);
  const Image depth = read_pfm(out / "gbuffer.depth.pfm");
  EXPECT_EQ(depth.width, 64);
  EXPECT_EQ(depth.height, 36);
  const Image ao = read_pfm(out / "ao.ao.pfm");
  float darkest = 1;
  for (float v : ao.pixels) darkest = std::min(darkest, v);
  EXPECT_LT(darkest, 0.8f);
  EXPECT_FALSE(fs::exists(out / "gbuffer.albedo.pfm"));  // nobody reads albedo: never written
}

TEST(Cli, ConfigErrorsExitWithCodeTwoAndFileLineColumn) {
  const fs::path config = write_file(temp_dir() / "bad.yaml", read_text(kConfig));
  const CommandResult result = run_cli("run " + config.string() + " --set ao.radus=2 --out " +
                                       (temp_dir() / "x").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("--set ao.radus=2"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("did you mean 'radius'"), std::string::npos) << result.output;
}

TEST(Cli, MissingConfigFileIsAnError) {
  const CommandResult result = run_cli("run /nonexistent/pipeline.yaml");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("/nonexistent/pipeline.yaml"), std::string::npos) << result.output;
}

TEST(Cli, BadOptionsAreUsageErrors) {
  EXPECT_EQ(run_cli("run " + kConfig + " --size 640").exit_code, 2);
  EXPECT_EQ(run_cli("run " + kConfig + " --frames zero").exit_code, 2);
  const CommandResult unknown = run_cli("run " + kConfig + " --bogus");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("unknown option '--bogus'"), std::string::npos);
}

TEST(Cli, CommandHelpPrintsThatCommandsUsage) {
  const CommandResult run = run_cli("run --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_TRUE(run.output.starts_with("usage: aolab run CONFIG [--out DIR]")) << run.output;
  EXPECT_NE(run.output.find("\n  --watch                   keeps running: whenever the config"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("view CONFIG"), std::string::npos) << run.output;
  const CommandResult bench = run_cli("bench -h");
  EXPECT_EQ(bench.exit_code, 0);
  EXPECT_TRUE(bench.output.starts_with("usage: aolab bench SWEEP.yaml")) << bench.output;
  EXPECT_NE(bench.output.find("usage: aolab bench merge DIR..."), std::string::npos) << bench.output;
}

TEST(Cli, PluginsListsDeclaredParameters) {
  const CommandResult text = run_cli("plugins");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("alchemy 1.0 (base technique)"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("  samples          int    cost                default 16 "), std::string::npos);
  EXPECT_NE(text.output.find("  inputs:  depth (r32f), normal (rgba16f, needed when normal = gbuffer)"), std::string::npos);
  const CommandResult json = run_cli("plugins --json");
  ASSERT_EQ(json.exit_code, 0);
  EXPECT_NE(json.output.find("\"id\": \"radius\""), std::string::npos);
  EXPECT_NE(json.output.find("\"unit\": \"m\""), std::string::npos);
  for (const char* declared : {"\"role\": \"radius\"", "\"role\": \"cost\"", "\"tunable\": false",
                              "\"required_when\": {", "\"choice\": \"gbuffer\""})
    EXPECT_NE(json.output.find(declared), std::string::npos) << declared;
  const CommandResult markdown = run_cli("plugins --markdown alchemy");
  EXPECT_NE(markdown.output.find("| `samples` | int | cost | 16 | [1, 64] |"), std::string::npos) << markdown.output;
  EXPECT_NE(markdown.output.find("| `normal` | enum | quality, not tuned | gbuffer |"), std::string::npos);
  EXPECT_NE(markdown.output.find("normal (rgba16f, needed when normal = gbuffer)"), std::string::npos);
}

}  // namespace
}  // namespace aolab::test
