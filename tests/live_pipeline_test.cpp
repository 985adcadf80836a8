#include "pipeline/live_pipeline.hpp"
#include "plugin/plugin_loader.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

constexpr milliseconds kPatience{5000};  // waited in full only when a change goes unseen

const std::string kHeader =
    "output: {width: 48, height: 32}\n"
    "camera: {eye: [0, 2, 4], target: [0, 0, 0], fov_y_deg: 60}\n"
    "passes:\n"
    "  - {name: gbuffer, plugin: gbuffer}\n";

std::string tint_pass(const std::string& params) {
  return "  - {name: ao, plugin: tint, params: {" + params + "}, inputs: {depth: gbuffer.depth}}\n";
}

std::string depth_only_shader(const std::string& main_line) {
  return "#version 450 core\nuniform sampler2D u_depth;\nlayout(location = 0) out float o_ao;\n" + main_line + "\n";
}

const std::string kDepthOverTen =
    "void main() { o_ao = exp(-texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r / 10.0); }";
const std::string kDepthOverTwo =
    "void main() { o_ao = exp(-texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r / 2.0); }";

// As editors and linkers replace a file: a new one renamed over it.
void replace_by_rename(const fs::path& file, const fs::path& replacement) {
  const fs::path temporary = file.string() + ".new";
  fs::copy_file(replacement, temporary, fs::copy_options::overwrite_existing);
  fs::rename(temporary, file);
}

void save_by_rename(const fs::path& file, const std::string& text) {
  const fs::path temporary = file.string() + ".saving";
  std::ofstream(temporary) << text;
  fs::rename(temporary, file);
}

bool contains(const std::vector<fs::path>& files, const fs::path& file) {
  return std::find(files.begin(), files.end(), file) != files.end();
}

// Each test gets a folder of its own: shaders first on AOLAB_SHADER_PATH, plugins copied from the
// test plugin build, the config file. AOLAB_SHADER_PATH is put back afterwards.
class LivePipelineTest : public testing::Test {
 protected:
  void SetUp() override {
    plugins();  // sets the test process's AOLAB_SHADER_PATH
    saved_shader_path_ = std::getenv("AOLAB_SHADER_PATH");
    setenv("AOLAB_SHADER_PATH", (shaders_.string() + ":" + saved_shader_path_).c_str(), 1);
    ensure_gl_context();
    fs::create_directories(plugin_folder_);
    fs::copy_file(fs::path(AOLAB_TEST_PLUGIN_DIR) / "aolab_tint.so", plugin_folder_ / "aolab_tint.so");
    fs::copy_file(fs::path(AOLAB_TEST_PLUGIN_DIR) / "aolab_depth_only.so", plugin_folder_ / "aolab_depth_only.so");
  }
  void TearDown() override { setenv("AOLAB_SHADER_PATH", saved_shader_path_.c_str(), 1); }

  std::unique_ptr<LivePipeline> make_live(const std::string& yaml) {
    write_file(config_, yaml);
    PluginRegistry registry;
    LoadReport report;
    load_plugins({AOLAB_BUILD_PLUGIN_DIR, plugin_folder_}, registry, report);
    EXPECT_EQ(report.problems, std::vector<std::string>{});
    const fs::path config = config_;
    return std::make_unique<LivePipeline>(std::move(registry), [config](const PluginRegistry& plugins) {
      return load_pipeline(config, {}, plugins, builtin_scene_names());
    });
  }

  static double rendered_mean(LivePipeline& live) {
    live.run().render(1);
    return channel_stats(live.run().read("ao", "ao")).mean;
  }

  const fs::path folder_ = temp_dir();
  const fs::path shaders_ = folder_ / "shaders";
  const fs::path plugin_folder_ = folder_ / "plugins";
  const fs::path config_ = folder_ / "pipeline.yaml";
  std::string saved_shader_path_;
};

TEST_F(LivePipelineTest, AnEditedShaderCopyRendersAndABrokenOneKeepsTheLastGood) {
  const fs::path shader = write_file(shaders_ / "depth_only/depth_only.frag", depth_only_shader(kDepthOverTen));
  auto live = make_live(kHeader + "  - {name: ao, plugin: depth_only, inputs: {depth: gbuffer.depth}}\n");
  const double over_ten = rendered_mean(*live);
  EXPECT_EQ(live->poll(milliseconds::zero()).changed, std::vector<fs::path>{});

  save_by_rename(shader, depth_only_shader(kDepthOverTwo));
  const LivePipeline::Update edited = live->poll(kPatience);
  EXPECT_TRUE(contains(edited.changed, shader));
  EXPECT_EQ(edited.errors, std::vector<std::string>{});
  EXPECT_TRUE(edited.rebuilt);
  const double over_two = rendered_mean(*live);
  EXPECT_LT(over_two, over_ten - 0.1);
  const Image depth = live->run().read("gbuffer", "depth");
  EXPECT_NEAR(live->run().read("ao", "ao").at(24, 8), std::exp(-depth.at(24, 8) / 2.0f), 1e-3f);

  const std::string broken_line = "void main() { o_ao = undefined_name; }";
  save_by_rename(shader, depth_only_shader(broken_line));
  const LivePipeline::Update broken = live->poll(kPatience);
  EXPECT_FALSE(broken.rebuilt);
  ASSERT_EQ(broken.errors.size(), 1u);
  EXPECT_TRUE(broken.errors[0].starts_with(shader.string() + ":4: ")) << broken.errors[0];
  EXPECT_NE(broken.errors[0].find("undefined_name"), std::string::npos) << broken.errors[0];
  EXPECT_TRUE(broken.errors[0].ends_with("\n    " + broken_line)) << broken.errors[0];
  EXPECT_DOUBLE_EQ(rendered_mean(*live), over_two);
}

TEST_F(LivePipelineTest, AnEditedConfigRendersAndAnInvalidOneKeepsTheLastGood) {
  auto live = make_live(kHeader + tint_pass("strength: 0.3"));
  EXPECT_NEAR(rendered_mean(*live), 0.3, 1e-3);

  save_by_rename(config_, kHeader + tint_pass("strength: 0.6"));
  const LivePipeline::Update edited = live->poll(kPatience);
  EXPECT_TRUE(contains(edited.changed, config_));
  EXPECT_EQ(edited.errors, std::vector<std::string>{});
  EXPECT_TRUE(edited.rebuilt);
  EXPECT_NEAR(rendered_mean(*live), 0.6, 1e-3);

  const std::string invalid_line = tint_pass("strength: 1.5");
  save_by_rename(config_, kHeader + invalid_line);
  const LivePipeline::Update invalid = live->poll(kPatience);
  EXPECT_FALSE(invalid.rebuilt);
  ASSERT_EQ(invalid.errors.size(), 1u);
  EXPECT_TRUE(invalid.errors[0].starts_with(config_.string() + ":5:")) << invalid.errors[0];
  EXPECT_NE(invalid.errors[0].find("strength"), std::string::npos) << invalid.errors[0];
  EXPECT_TRUE(invalid.errors[0].ends_with("\n    " + invalid_line.substr(0, invalid_line.size() - 1)))
      << invalid.errors[0];
  EXPECT_NEAR(rendered_mean(*live), 0.6, 1e-3);
  EXPECT_DOUBLE_EQ(live->run().config().passes[1].params.number("strength"), 0.6);
}

TEST_F(LivePipelineTest, ARebuiltPluginKeepsTheValuesThatStillExistAndAnotherAbiIsRefused) {
  const fs::path library = plugin_folder_ / "aolab_tint.so";
  auto live = make_live(kHeader + tint_pass("strength: 0.3, gain: 0.5"));
  EXPECT_NEAR(rendered_mean(*live), 0.15, 1e-3);
  PipelineConfig edited = live->run().config();  // as the viewer edits a parameter
  edited.passes[1].params.values[edited.passes[1].params.index_of("strength")] = {0.4};
  live->set_config(std::move(edited));
  EXPECT_NEAR(rendered_mean(*live), 0.2, 1e-3);

  replace_by_rename(library, fs::path(AOLAB_TEST_PLUGIN_V2_DIR) / "aolab_tint.so");
  const LivePipeline::Update rebuilt = live->poll(kPatience);
  EXPECT_EQ(rebuilt.changed, std::vector<fs::path>{library});
  EXPECT_EQ(rebuilt.errors, std::vector<std::string>{});
  EXPECT_TRUE(rebuilt.rebuilt);
  EXPECT_STREQ(live->plugins().find("tint")->version, "2.0");
  const ParamValues& params = live->run().config().passes[1].params;
  EXPECT_DOUBLE_EQ(params.number("strength"), 0.4);
  EXPECT_FALSE(params.has("gain"));
  EXPECT_DOUBLE_EQ(params.number("offset"), 0.25);
  EXPECT_NEAR(rendered_mean(*live), 0.4 + 0.25, 1e-3);

  replace_by_rename(library, fs::path(AOLAB_TEST_PLUGIN_DIR) / "aolab_wrong_abi.so");
  const LivePipeline::Update refused = live->poll(kPatience);
  EXPECT_FALSE(refused.rebuilt);
  EXPECT_EQ(refused.errors, std::vector<std::string>{library.string() + ": plugin ABI version " +
                                                     std::to_string(kAbiVersion + 98) + ", host ABI version " +
                                                     std::to_string(kAbiVersion) +
                                                     "; plugin skipped (rebuild it against this SDK)"});
  EXPECT_STREQ(live->plugins().find("tint")->version, "2.0");
  EXPECT_NEAR(rendered_mean(*live), 0.65, 1e-3);
}

TEST_F(LivePipelineTest, AConfigWhoseShaderDoesNotBuildIsReadAgainOnceTheShaderIsFixed) {
  const std::string broken_line = "void main() { o_ao = undefined_name; }";
  const fs::path shader = write_file(shaders_ / "depth_only/depth_only.frag", depth_only_shader(broken_line));
  auto live = make_live(kHeader + tint_pass("strength: 0.3"));
  EXPECT_NEAR(rendered_mean(*live), 0.3, 1e-3);

  save_by_rename(config_, kHeader + "  - {name: ao, plugin: depth_only, inputs: {depth: gbuffer.depth}}\n");
  const LivePipeline::Update broken = live->poll(kPatience);
  EXPECT_FALSE(broken.rebuilt);
  ASSERT_EQ(broken.errors.size(), 1u);
  EXPECT_TRUE(broken.errors[0].starts_with(shader.string() + ":4: ")) << broken.errors[0];
  EXPECT_NEAR(rendered_mean(*live), 0.3, 1e-3);

  save_by_rename(shader, depth_only_shader(kDepthOverTen));
  const LivePipeline::Update fixed = live->poll(kPatience);
  EXPECT_EQ(fixed.changed, std::vector<fs::path>{shader});
  EXPECT_EQ(fixed.errors, std::vector<std::string>{});
  EXPECT_TRUE(fixed.rebuilt);
  EXPECT_EQ(live->run().config().passes[1].plugin, "depth_only");
  live->run().render(1);
  const Image depth = live->run().read("gbuffer", "depth");
  EXPECT_NEAR(live->run().read("ao", "ao").at(24, 8), std::exp(-depth.at(24, 8) / 10.0f), 1e-3f);
}

TEST_F(LivePipelineTest, AReloadedConfigKeepsTheEditsItDidNotChange) {
  auto live = make_live(kHeader + tint_pass("strength: 0.3, gain: 0.5"));
  ParamValues params = live->run().config().passes[1].params;  // as the viewer's slider edits it
  params.values[params.index_of("gain")] = {1.0};
  live->run().set_params("ao", params);
  EXPECT_NEAR(rendered_mean(*live), 0.3, 1e-3);

  save_by_rename(config_, kHeader + tint_pass("strength: 0.6, gain: 0.5"));
  const LivePipeline::Update kept = live->poll(kPatience);
  EXPECT_TRUE(kept.rebuilt);
  EXPECT_EQ(kept.dropped_edits, std::vector<std::string>{});
  EXPECT_DOUBLE_EQ(live->run().config().passes[1].params.number("gain"), 1.0) << "the file left gain alone";
  EXPECT_NEAR(rendered_mean(*live), 0.6, 1e-3);

  params = live->run().config().passes[1].params;
  params.values[params.index_of("strength")] = {0.2};
  live->run().set_params("ao", params);
  save_by_rename(config_, kHeader + tint_pass("strength: 0.8, gain: 0.5"));
  const LivePipeline::Update overridden = live->poll(kPatience);
  EXPECT_TRUE(overridden.rebuilt);
  EXPECT_EQ(overridden.dropped_edits, std::vector<std::string>{"ao.strength (the file now says 0.8)"});
  EXPECT_NEAR(rendered_mean(*live), 0.8, 1e-3) << "the file's strength, the window's gain";
}

TEST_F(LivePipelineTest, AnEditedSceneFileRendersTheNewGeometryAndKeepsTheCamera) {
  const std::string floor = "instances:\n  - {name: floor, shape: plane, size: [20, 20]}\n";
  const fs::path scene = write_file(folder_ / "scene.yaml", floor);
  auto live = make_live("scene: scene.yaml\n" + kHeader + tint_pass("strength: 0.3"));
  CameraConfig camera = live->run().config().camera;
  camera.eye = {0, 3, 3};
  live->run().set_camera(camera);
  live->run().render(1);
  const float floor_depth = live->run().read("gbuffer", "depth").at(24, 16);

  save_by_rename(scene, floor + "  - {name: box, shape: box, size: [1, 1, 1], translate: [0, 0.5, 0]}\n");
  const LivePipeline::Update update = live->poll(kPatience);
  EXPECT_TRUE(contains(update.changed, scene));
  EXPECT_EQ(update.errors, std::vector<std::string>{});
  EXPECT_TRUE(update.rebuilt);
  EXPECT_EQ(live->run().config().camera.eye, glm::vec3(0, 3, 3));
  live->run().render(1);
  const float box_depth = live->run().read("gbuffer", "depth").at(24, 16);
  EXPECT_LT(box_depth, floor_depth - 0.4f) << "the box's face, 3.5 m away, hides the floor 4.2 m away";

  save_by_rename(scene, "instances: [{shape: teapot}]\n");
  const LivePipeline::Update broken = live->poll(kPatience);
  EXPECT_FALSE(broken.rebuilt);
  ASSERT_EQ(broken.errors.size(), 1u);
  EXPECT_NE(broken.errors[0].find(scene.string()), std::string::npos) << broken.errors[0];
  live->run().render(1);
  EXPECT_FLOAT_EQ(live->run().read("gbuffer", "depth").at(24, 16), box_depth) << "the last good scene keeps rendering";
}

TEST_F(LivePipelineTest, ALibraryThatNowDeclaresAnotherPluginIsRefused) {
  const fs::path library = plugin_folder_ / "aolab_tint.so";
  auto live = make_live(kHeader + tint_pass("strength: 0.3"));
  replace_by_rename(library, fs::path(AOLAB_TEST_PLUGIN_DIR) / "aolab_depth_only.so");
  const LivePipeline::Update refused = live->poll(kPatience);
  EXPECT_FALSE(refused.rebuilt);
  EXPECT_EQ(refused.errors,
            std::vector<std::string>{library.string() + ": now declares plugin 'depth_only', not 'tint'; reload skipped"});
  EXPECT_STREQ(live->plugins().find("tint")->version, "1.0");
  EXPECT_NEAR(rendered_mean(*live), 0.3, 1e-3);
}

}  // namespace
}  // namespace aolab::test
