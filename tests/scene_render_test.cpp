// Every built-in scene renders through every pipeline in configs/, from each of its views.
#include "gl/readback.hpp"
#include "pipeline/pipeline_config.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/study_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> configs() {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(AOLAB_SOURCE_DIR "/configs"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The config's own camera for a scene without views, else each view in turn.
std::vector<std::vector<std::string>> camera_overrides(const SceneDefinition& scene) {
  if (scene.views.empty()) return {{}};
  std::vector<std::vector<std::string>> overrides;
  for (const Viewpoint& view : scene.views) overrides.push_back({"camera={view: " + view.name + "}"});
  return overrides;
}

std::string gbuffer_pass(const PipelineConfig& config) {
  for (const PassConfig& pass : config.passes)
    if (pass.plugin == "gbuffer") return pass.name;
  ADD_FAILURE() << config.file << " has no gbuffer pass";
  return "";
}

class SceneRender : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneRender, ThroughEveryConfigFromEveryView) {
  const SceneDefinition& scene = *find_builtin_scene(GetParam());
  if (scene.name == "bunny" && !fs::exists(kBunnyObj)) GTEST_SKIP() << kBunnyObj << " is not installed";
  ensure_gl_context();
  for (const fs::path& config_file : configs())
    for (std::vector<std::string> overrides : camera_overrides(scene)) {
      overrides.insert(overrides.end(), {"scene=" + scene.name, "output.width=48", "output.height=27"});
      SCOPED_TRACE(config_file.filename().string() + (overrides.size() > 3 ? " " + overrides.front() : ""));
      PipelineRun run(plugins(), load_pipeline(config_file, overrides, plugins(), builtin_scene_names()));
      run.render(1);
      const Stats final_image = channel_stats(read_texture(run.renderer().final_output()));
      EXPECT_TRUE(std::isfinite(final_image.mean));
      EXPECT_GE(final_image.min, 0.0f);
      EXPECT_LT(channel_stats(run.read(gbuffer_pass(run.config()), "depth")).min, run.config().camera.far)
          << "the view shows nothing of the scene";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneRender, ::testing::ValuesIn(builtin_scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace aolab::test
