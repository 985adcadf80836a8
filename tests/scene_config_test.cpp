// How a pipeline config names its scene and frames it: built-in names and scene files, the camera
// taken from the scene's views, and what overrides it.
#include "io/config_error.hpp"
#include "pipeline/pipeline_config.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kHeader = "output: {width: 64, height: 36}\n";
const std::string kPasses = "passes:\n  - {name: gbuffer, plugin: gbuffer}\n";
const std::string kCamera = "camera: {eye: [9, 9, 9], target: [0, 0, 0], fov_y_deg: 70}\n";

PipelineConfig load(const std::string& yaml, const std::vector<std::string>& overrides = {},
                    const fs::path& file = temp_dir() / "pipeline.yaml") {
  return load_pipeline(write_file(file, yaml), overrides, plugins(), builtin_scene_names());
}

std::string error(const std::string& yaml, const std::vector<std::string>& overrides = {},
                  const fs::path& file = temp_dir() / "pipeline.yaml") {
  try {
    load(yaml, overrides, file);
  } catch (const ConfigError& e) {
    return e.message() + " @ " + (e.location().origin.empty() ? std::to_string(e.location().line) + ":" +
                                                                    std::to_string(e.location().column)
                                                              : e.location().origin);
  }
  ADD_FAILURE() << "the config loaded without an error";
  return "";
}

TEST(SceneConfig, WithoutACameraTheSceneFirstViewFramesIt) {
  const PipelineConfig config = load(kHeader + "scene: corner\n" + kPasses);
  EXPECT_EQ(config.camera.eye, glm::vec3(0, 1.5f, 4));
  EXPECT_EQ(config.camera.target, glm::vec3(0, 0.5f, 0));
  EXPECT_EQ(config.camera.fov_y_deg, 50.0f);
  EXPECT_EQ(config.camera.up, glm::vec3(0, 1, 0));
  EXPECT_EQ(config.camera.far, 100.0f);
}

TEST(SceneConfig, CameraViewPicksAViewAndKeysReplaceItsValues) {
  const PipelineConfig config = load(kHeader + "scene: corner\ncamera: {view: oblique, fov_y_deg: 30, far: 60}\n" + kPasses);
  EXPECT_EQ(config.camera.eye, glm::vec3(3, 2, 4));
  EXPECT_EQ(config.camera.target, glm::vec3(0, 0.5f, 0));
  EXPECT_EQ(config.camera.fov_y_deg, 30.0f);
  EXPECT_EQ(config.camera.far, 60.0f);
}

TEST(SceneConfig, ViewOverrideReplacesTheFileCameraAndLaterSetsStillApply) {
  // `aolab run --view oblique --set camera.fov_y_deg=20` passes these overrides.
  const PipelineConfig config =
      load(kHeader + "scene: corner\n" + kCamera + kPasses, {"camera={view: oblique}", "camera.fov_y_deg=20"});
  EXPECT_EQ(config.camera.eye, glm::vec3(3, 2, 4));
  EXPECT_EQ(config.camera.fov_y_deg, 20.0f);
}

TEST(SceneConfig, AnExplicitCameraWins) {
  const PipelineConfig config = load(kHeader + "scene: corner\n" + kCamera + kPasses);
  EXPECT_EQ(config.camera.eye, glm::vec3(9, 9, 9));
  EXPECT_EQ(config.camera.fov_y_deg, 70.0f);
}

TEST(SceneConfig, UnknownViewSuggestsAndLists) {
  EXPECT_EQ(error(kHeader + "scene: corner\ncamera: {view: fornt}\n" + kPasses),
            "unknown view 'fornt' of scene 'corner' (did you mean 'front'?); its views are front, oblique @ 3:16");
  EXPECT_EQ(error(kHeader + "scene: corner\n" + kPasses, {"camera={view: side}"}),
            "unknown view 'side' of scene 'corner'; its views are front, oblique @ --set camera={view: side}");
}

TEST(SceneConfig, SceneWithoutViewsNeedsTheCamera) {
  EXPECT_EQ(error(kHeader + "scene: default\ncamera: {view: front}\n" + kPasses),
            "scene 'default' has no views; give camera.eye, camera.target and camera.fov_y_deg @ 3:16");
  EXPECT_EQ(error(kHeader + "scene: default\n" + kPasses), "missing required key 'camera' @ 1:1");
}

TEST(SceneConfig, SceneFilesAreRelativeToTheConfig) {
  const fs::path folder = temp_dir();
  write_file(folder / "scenes" / "room.yaml", "instances: [{shape: box, size: [4, 3, 4]}]\n"
                                              "views: {inside: {eye: [0, 1, 1], target: [0, 1, -1], fov_y_deg: 80}}\n");
  const PipelineConfig config = load(kHeader + "scene: ../scenes/room.yaml\n" + kPasses, {}, folder / "configs" / "room.yaml");
  EXPECT_EQ(config.scene, (folder / "scenes" / "room.yaml").string());
  EXPECT_EQ(config.camera.fov_y_deg, 80.0f);
}

TEST(SceneConfig, SceneFilesFromTheCommandLineAreRelativeToTheWorkingDirectory) {
  const fs::path folder = temp_dir();
  write_file(folder / "room.yaml", "instances: [{shape: box, size: [4, 3, 4]}]\n");
  const fs::path before = fs::current_path();
  fs::current_path(folder);
  const PipelineConfig config = load(kHeader + kCamera + kPasses, {"scene=room.yaml"}, folder / "configs" / "p.yaml");
  fs::current_path(before);
  EXPECT_EQ(config.scene, "room.yaml");
}

TEST(SceneConfig, MissingSceneFile) {
  const fs::path file = temp_dir() / "pipeline.yaml";
  try {
    load(kHeader + "scene: models/castle.glb\n" + kCamera + kPasses, {}, file);
    FAIL() << "loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.what(), file.string() + ":2:8: error: scene file 'models/castle.glb' not found: no file " +
                            (file.parent_path() / "models" / "castle.glb").string());
  }
}

TEST(SceneConfig, AGltfSceneIsFramedByCameraSettings) {
  const fs::path folder = temp_dir();
  write_file(folder / "tri.gltf", "{}");  // read only when the run builds the scene
  const std::string yaml = kHeader + "scene: tri.gltf\n" + kPasses;
  EXPECT_EQ(error(yaml, {}, folder / "pipeline.yaml"), "missing required key 'camera' @ 1:1");
  const PipelineConfig config = load(yaml, {"camera.eye=[0,2,5]", "camera.target=[0,0,0]", "camera.fov_y_deg=50"},
                                     folder / "pipeline.yaml");
  EXPECT_EQ(config.camera.eye, glm::vec3(0, 2, 5));
  EXPECT_EQ(config.scene, (folder / "tri.gltf").string());
}

}  // namespace
}  // namespace aolab::test
