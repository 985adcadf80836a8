// What a plugin author is told: the uniform audit, NaN/Inf reports, `aolab check` and
// `aolab new-plugin`.
#include "pipeline/non_finite.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = AOLAB_SOURCE_DIR "/configs/alchemy.yaml";
const std::string kAlchemyRun =
    "output: {width: 64, height: 36}\nscene: box\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n"
    "  - {name: ao, plugin: alchemy, inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}\n";

std::string read_text(const fs::path& file) {
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  return text.str();
}

// A copy of alchemy's shader with every `from` replaced by `to`, in a folder to put first on
// AOLAB_SHADER_PATH; that folder.
fs::path edited_alchemy_shader(const std::string& from, const std::string& to) {
  std::string shader = read_text(AOLAB_SOURCE_DIR "/plugins/alchemy/alchemy.frag");
  if (shader.find(from) == std::string::npos) throw std::runtime_error("alchemy.frag has no '" + from + "' to edit");
  for (std::size_t at = shader.find(from); at != std::string::npos; at = shader.find(from, at + to.size()))
    shader.replace(at, from.size(), to);
  const fs::path shaders = temp_dir();
  write_file(shaders / "alchemy/alchemy.frag", shader);
  return shaders;
}

// Runs `yaml` for one frame with `shaders` first on the shader path.
std::unique_ptr<PipelineRun> run_with_shaders(const fs::path& shaders, const std::string& yaml) {
  plugins();  // sets the test process's AOLAB_SHADER_PATH
  const std::string saved = std::getenv("AOLAB_SHADER_PATH");
  setenv("AOLAB_SHADER_PATH", (shaders.string() + ":" + saved).c_str(), 1);
  auto run = make_run(yaml);
  setenv("AOLAB_SHADER_PATH", saved.c_str(), 1);
  testing::internal::CaptureStderr();
  run->render(1);
  testing::internal::GetCapturedStderr();
  return run;
}

TEST(UniformAudit, BuiltInPluginsAreClean) {
  auto run = make_run(kAlchemyRun);
  run->render(1);
  EXPECT_TRUE(run->renderer().warnings().empty()) << run->renderer().warnings().front();
}

TEST(UniformAudit, AMisspelledUniformIsReportedBothWays) {
  const fs::path shaders = edited_alchemy_shader("u_radius", "u_raduis");
  auto run = run_with_shaders(shaders, kAlchemyRun);
  const std::vector<std::string> expected = {
      "pass 'ao': uniform u_raduis in " + (shaders / "alchemy/alchemy.frag").string() +
          " is set by no parameter, input or host value of plugin alchemy",
      "pass 'ao': parameter 'radius' of plugin alchemy reaches nothing: no shader declares u_radius and the plugin's "
      "code never reads it"};
  EXPECT_EQ(run->renderer().warnings(), expected);
}

TEST(NonFinite, ANanOutputIsCountedPerPass) {
  const fs::path shaders = edited_alchemy_shader("o_ao = pow(visibility, K);", "o_ao = log(-1.0 - visibility);");
  auto run = run_with_shaders(shaders, kAlchemyRun);
  const std::vector<NonFiniteOutput> found = non_finite_outputs(*run);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].output, "ao.ao");
  EXPECT_GT(found[0].pixels, 64u * 36u / 2);  // every geometry pixel; sky writes 1
}

TEST(CheckCommand, PrintsEveryCheckWithItsValue) {
  const CommandResult result = run_cli("check alchemy");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "ok    alchemy: contact crease darkens")) << result.output;
  EXPECT_TRUE(contains(result.output, "ok    alchemy: darker as sigma grows")) << result.output;
  EXPECT_TRUE(contains(result.output, "ok    alchemy: as mssao's base: 1 on sky")) << result.output;
  EXPECT_TRUE(contains(result.output, "every check passed")) << result.output;
}

// tint writes a constant (0.5 by default): the plane and sky checks fail.
TEST(CheckCommand, AFailingPluginExitsWithOne) {
  plugins();  // sets AOLAB_SHADER_PATH, which the command inherits, to the test plugins' shaders
  const CommandResult result =
      run_command("AOLAB_PLUGIN_PATH=" AOLAB_TEST_PLUGIN_DIR " " AOLAB_CLI " check tint 2>&1");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_TRUE(contains(result.output, "FAIL  tint: ")) << result.output;
  EXPECT_TRUE(contains(result.output, "check(s) failed")) << result.output;
  const CommandResult unknown = run_cli("check no_such_plugin");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.output,
            "aolab: unknown plugin 'no_such_plugin' (`aolab plugins --paths` shows where plugins are looked for)\n");
}

TEST(NewPluginCommand, WritesTheSkeletonOnce) {
  const fs::path folder = temp_dir() / "my_ao";
  const CommandResult made = run_cli("new-plugin my_ao --kind multipass --dir " + folder.string());
  EXPECT_EQ(made.exit_code, 0) << made.output;
  for (const char* file : {"CMakeLists.txt", "my_ao.cpp", "my_ao.frag", "my_ao_blur.frag", "my_ao.yaml", "README.md"})
    EXPECT_TRUE(fs::is_regular_file(folder / file)) << file;
  EXPECT_TRUE(contains(read_text(folder / "CMakeLists.txt"), "aolab_add_plugin(my_ao my_ao.cpp)"));
  EXPECT_TRUE(contains(read_text(folder / "my_ao.cpp"), "create_pass<Technique>"));
  const CommandResult again = run_cli("new-plugin my_ao --dir " + folder.string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(again.output, "aolab: " + folder.string() + ": already exists and is not an empty folder; choose another --dir\n");
  const CommandResult bad = run_cli("new-plugin My-AO");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.output,
            "aolab: plugin name 'My-AO': expected lower-case letters, digits and '_', starting with a letter\n");
}

}  // namespace
}  // namespace aolab::test
