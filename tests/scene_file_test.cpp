// Scene files: what each instance, view and path of a YAML scene gives, and the located error for
// each way a scene file can be wrong.
#include "io/config_error.hpp"
#include "scene/mesh_ops.hpp"
#include "scene/scene_file.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

Scene load(const std::string& yaml, const fs::path& folder = temp_dir()) {
  return read_scene_file(write_file(folder / "scene.yaml", yaml)).build();
}

// What reading the file throws, with the file's path taken out.
std::string error(const std::string& yaml) {
  const fs::path file = write_file(temp_dir() / "scene.yaml", yaml);
  try {
    read_scene_file(file);
  } catch (const ConfigError& e) {
    std::string message = e.what();
    return message.rfind(file.string(), 0) == 0 ? message.substr(file.string().size()) : message;
  }
  ADD_FAILURE() << "the scene file loaded without an error";
  return "";
}

const Mesh& mesh(const Scene& scene, const std::string& name) {
  const auto found = std::find_if(scene.meshes.begin(), scene.meshes.end(), [&](const Mesh& m) { return m.name == name; });
  EXPECT_NE(found, scene.meshes.end()) << "no mesh " << name;
  return *found;
}

TEST(SceneFile, EveryShapeWithItsTriangleCount) {
  const Scene scene = load(R"(instances:
  - {shape: plane, size: [4, 2]}
  - {shape: box, size: [1, 2, 3]}
  - {shape: sphere, radius: 0.5, rings: 8}
  - {shape: cylinder, radius: 0.5, height: 2, segments: 10}
  - {shape: prism, size: [4, 1, 3]}
  - {shape: torus, radius: 1, tube_radius: 0.25, segments: 12, sides: 6}
)");
  ASSERT_EQ(scene.meshes.size(), 6u);
  const std::size_t expected[] = {2, 12, 2 * 8 * (2 * 8 - 2), 4 * 10, 8, 2 * 12 * 6};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(scene.meshes[i].triangle_count(), expected[i]) << scene.meshes[i].name;
  EXPECT_EQ(scene.meshes[0].name, "plane_1");
  EXPECT_EQ(scene.meshes[5].name, "torus_6");
  EXPECT_EQ(scene.name, "scene");
}

TEST(SceneFile, TransformScalesRotatesThenTranslates) {
  const Scene scene = load(R"(instances:
  - {name: slab, shape: box, size: [2, 1, 4], rotate_deg: [0, 90, 0], translate: [1, 0.5, 0], colour: [0.1, 0.2, 0.3]}
  - {name: egg, shape: sphere, radius: 1, scale: [2, 1, 1]}
  - {name: small, shape: box, size: [1, 1, 1], scale: 0.5, translate: [0, 0, 10]}
)");
  const Bounds slab = mesh_bounds(mesh(scene, "slab"));
  EXPECT_EQ(slab.min, glm::vec3(-1, 0, -1));  // a quarter turn about y swaps the x and z sizes exactly
  EXPECT_EQ(slab.max, glm::vec3(3, 1, 1));
  EXPECT_EQ(mesh(scene, "slab").albedo, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_FLOAT_EQ(mesh_bounds(mesh(scene, "egg")).max.x, 2.0f);
  EXPECT_EQ(mesh_bounds(mesh(scene, "small")).max, glm::vec3(0.25f, 0.25f, 10.25f));
  EXPECT_EQ(mesh(scene, "egg").albedo, Mesh{}.albedo);
}

TEST(SceneFile, ModelFilesAreRelativeToTheSceneFile) {
  const fs::path folder = temp_dir();
  write_file(folder / "models" / "quad.obj", "v 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\nf 1 2 3 4\n");
  const Scene scene = load("instances:\n  - {file: models/quad.obj, translate: [0, 2, 0], scale: 3}\n", folder);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].name, "quad/quad");
  EXPECT_EQ(scene.bounds().min, glm::vec3(0, 2, 0));
  EXPECT_EQ(scene.bounds().max, glm::vec3(3, 2, 3));
}

TEST(SceneFile, ViewsAndPaths) {
  const SceneDefinition scene = read_scene_file(write_file(temp_dir() / "scene.yaml", R"(instances: [{shape: plane, size: [1, 1]}]
views:
  front: {eye: [0, 1, 5], target: [0, 0, 0], fov_y_deg: 50}
  side: {eye: [5, 1, 0], target: [0, 0, 0], fov_y_deg: 40}
paths:
  around: {orbit: {center: [0, 1, 0], radius: 4, height: 2, start_deg: 90, sweep_deg: 180}, fov_y_deg: 45, frames: 10}
  dolly: {keys: [{eye: [0, 1, 9], target: [0, 0, 0], fov_y_deg: 60}, {eye: [0, 1, 3], target: [0, 0, 0], fov_y_deg: 30}], frames: 3}
)"));
  ASSERT_EQ(scene.views.size(), 2u);
  EXPECT_EQ(scene.views[1].name, "side");
  EXPECT_EQ(scene.views[1].pose.eye, glm::vec3(5, 1, 0));
  EXPECT_EQ(scene.views[1].pose.fov_y_deg, 40.0f);
  ASSERT_EQ(scene.paths.size(), 2u);
  const Pose start = scene.paths[0].at(0);  // 90 degrees: on +x of the centre
  EXPECT_NEAR(start.eye.x, 4.0f, 1e-5f);
  EXPECT_NEAR(start.eye.z, 0.0f, 1e-5f);
  EXPECT_EQ(start.eye.y, 3.0f);
  EXPECT_EQ(start.fov_y_deg, 45.0f);
  EXPECT_EQ(scene.paths[1].frames, 3);
  EXPECT_EQ(scene.paths[1].at(1).eye, glm::vec3(0, 1, 6));
  EXPECT_EQ(scene.paths[1].at(1).fov_y_deg, 45.0f);
}

TEST(SceneFile, TheCourtyardAsset) {
  const SceneDefinition definition = read_scene_file(AOLAB_SOURCE_DIR "/assets/scenes/courtyard.yaml");
  const Scene scene = definition.build();
  EXPECT_EQ(scene.name, "courtyard");
  EXPECT_EQ(scene.meshes.size(), 13u);
  EXPECT_EQ(scene.triangle_count(), 4506u);
  EXPECT_EQ(scene.bounds().min, glm::vec3(-10, 0, -10));
  EXPECT_EQ(scene.bounds().max, glm::vec3(10, 3.4f, 10));
  ASSERT_EQ(scene.views.size(), 2u);
  EXPECT_EQ(scene.views[0].name, "gate");
  EXPECT_EQ(scene.paths.size(), 2u);
}

// Errors, located in the scene file

TEST(SceneFileErrors, UnknownShapeSuggestsAndLists) {
  EXPECT_EQ(error("instances:\n  - {shape: cilinder, radius: 1, height: 1}\n"),
            ":2:13: error: unknown shape 'cilinder' (did you mean 'cylinder'?); the shapes are plane, box, sphere, "
            "cylinder, prism, torus");
}

TEST(SceneFileErrors, KeyOfAnotherShape) {
  EXPECT_EQ(error("instances:\n  - {shape: sphere, radious: 1}\n"),
            ":2:21: error: unknown key 'instances[0].radious' (did you mean 'radius'?)");
}

TEST(SceneFileErrors, MissingSize) {
  EXPECT_EQ(error("instances:\n  - {shape: box}\n"), ":2:5: error: missing required key 'instances[0].size'");
}

TEST(SceneFileErrors, SizesArePositive) {
  EXPECT_EQ(error("instances:\n  - {shape: box, size: [1, -2, 1]}\n"),
            ":2:28: error: instances[0].size[1] = -2 is out of range [0.001, 10000] m");
}

TEST(SceneFileErrors, ColourChannelsAreInZeroToOne) {
  EXPECT_EQ(error("instances:\n  - {shape: plane, size: [1, 1], colour: [0.5, 2, 0]}\n"),
            ":2:48: error: instances[0].colour[1] = 2 is out of range [0, 1]");
}

TEST(SceneFileErrors, ModelFileMustExist) {
  const std::string message = error("instances:\n  - {file: nowhere.glb}\n");
  EXPECT_EQ(message.substr(0, message.find(" no file")), ":2:12: error: instances[0].file 'nowhere.glb' not found:");
}

TEST(SceneFileErrors, ModelFileMustBeAModel) {
  EXPECT_EQ(error("instances:\n  - {file: other.yaml}\n"),
            ":2:12: error: instances[0].file 'other.yaml' must be a .gltf, .glb or .obj file");
}

TEST(SceneFileErrors, NoInstances) {
  EXPECT_EQ(error("instances: []\n"), ":1:12: error: instances must list at least one instance");
}

TEST(SceneFileErrors, ViewLookingAtItsEye) {
  EXPECT_EQ(error("instances: [{shape: plane, size: [1, 1]}]\nviews:\n  top: {eye: [0, 1, 0], target: [0, 1, 0], fov_y_deg: 50}\n"),
            ":3:33: error: views.top.target must differ from views.top.eye");
}

TEST(SceneFileErrors, ViewStraightDown) {
  EXPECT_EQ(error("instances: [{shape: plane, size: [1, 1]}]\nviews:\n  top: {eye: [0, 5, 0], target: [0, 0, 0], fov_y_deg: 50}\n"),
            ":3:33: error: views.top.target must not be straight above or below the eye: the camera's up is +y");
}

TEST(SceneFileErrors, KeyframedPathNeedsTwoKeys) {
  EXPECT_EQ(error("instances: [{shape: plane, size: [1, 1]}]\npaths:\n"
                  "  still: {keys: [{eye: [0, 1, 5], target: [0, 0, 0], fov_y_deg: 50}], frames: 10}\n"),
            ":3:17: error: paths.still.keys must list at least 2 poses");
}

TEST(SceneFileErrors, YamlSyntax) {
  EXPECT_EQ(error("instances: [{shape: plane\n"), ":2:1: error: YAML syntax error: end of map flow not found");
}

}  // namespace
}  // namespace aolab::test
