// The built-in scenes: each one's triangle count, bounds and views, pinned, so that timings taken
// on them stay comparable; and that they are generated the same every time.
#include "scene/builtin_scenes.hpp"
#include "scene/mesh_ops.hpp"
#include "scene/study_scenes.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace aolab {
namespace {

struct Expected {
  const char* name;
  std::size_t triangles;
  glm::vec3 min, max;  // of the whole scene
  std::vector<std::string> views;
};

void PrintTo(const Expected& expected, std::ostream* out) { *out << expected.name; }

const Expected kScenes[] = {
    {"default", 4454, {-20, 0, -20}, {20, 2, 20}, {}},
    {"plane", 2, {-100, 0, -100}, {100, 0, 100}, {"oblique", "high"}},
    {"box", 14, {-100, 0, -100}, {100, 1, 100}, {"oblique"}},
    {"corner", 4, {-50, 0, 0}, {50, 50, 50}, {"front", "oblique"}},
    {"sphere_on_plane", 2 + 2 * 48 * (2 * 48 - 2), {-100, 0, -100}, {100, 2, 100}, {"side", "above"}},
    {"thin", 610, {-20, 0, -20}, {20, 3, 20}, {"front", "close"}},
    {"poles", 590, {-20, 0, -20}, {20, 3, 20}, {"front", "close"}},
    {"steps", 100, {-20, -6, -40}, {20, 6, 10}, {"front", "side"}},
    {"edge", 14, {-20, 0, -20}, {20, 2, 20}, {"main", "reveal"}},
    // The study's scenes; its Table 1 has about 10k, 16k and 26k triangles.
    {"forge", 10266, {-12, 0, -12}, {12, 4.771026f, 12}, {"front", "anvil"}},
    {"creature", 15826, {-8, -0.023702f, -8}, {8, 1.207981f, 8}, {"three_quarter", "back"}},
    {"village", 26126, {-30, 0, -30}, {30, 10.256848f, 30}, {"street", "aerial"}},
    {"bunny", 69666 + 2, {-10, 0, -10}, {10, 1.982466f, 10}, {"profile", "face"}},
};

class BuiltinScene : public ::testing::TestWithParam<Expected> {
 protected:
  void SetUp() override {
    if (std::string(GetParam().name) == "bunny" && !std::filesystem::exists(kBunnyObj))
      GTEST_SKIP() << kBunnyObj << " is not installed (scripts/install-deps.sh installs it)";
  }
};

void expect_near(glm::vec3 actual, glm::vec3 expected) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-5f) << "component " << i;
}

TEST_P(BuiltinScene, TriangleCountBoundsAndViews) {
  const Expected& expected = GetParam();
  const Scene scene = builtin_scene(expected.name);
  EXPECT_EQ(scene.name, expected.name);
  EXPECT_EQ(scene.triangle_count(), expected.triangles);
  expect_near(scene.bounds().min, expected.min);
  expect_near(scene.bounds().max, expected.max);
  std::vector<std::string> views;
  for (const Viewpoint& view : scene.views) views.push_back(view.name);
  EXPECT_EQ(views, expected.views);
  for (const Mesh& mesh : scene.meshes) {
    EXPECT_EQ(mesh.normals.size(), mesh.positions.size()) << mesh.name;
    for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.positions.size()) << mesh.name;
  }
}

TEST_P(BuiltinScene, IsTheSameEveryTime) {
  const Scene first = builtin_scene(GetParam().name);
  const Scene second = builtin_scene(GetParam().name);
  ASSERT_EQ(first.meshes.size(), second.meshes.size());
  for (std::size_t i = 0; i < first.meshes.size(); ++i) {
    EXPECT_EQ(first.meshes[i].positions, second.meshes[i].positions);
    EXPECT_EQ(first.meshes[i].indices, second.meshes[i].indices);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, BuiltinScene, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<Expected>& info) { return std::string(info.param.name); });

TEST(BuiltinScenes, NamesInOrder) {
  EXPECT_EQ(builtin_scene_names(), (std::vector<std::string>{"default", "plane", "box", "corner", "sphere_on_plane", "thin",
                                                             "poles", "steps", "edge", "forge", "creature", "village", "bunny"}));
}

// Bounds of a scene's meshes other than its ground (and street).
Bounds content_bounds(const Scene& scene) {
  Bounds bounds;
  for (const Mesh& mesh : scene.meshes) {
    if (mesh.name == "ground" || mesh.name == "street") continue;
    const Bounds part = mesh_bounds(mesh);
    bounds.add(part.min);
    bounds.add(part.max);
  }
  return bounds;
}

TEST(BuiltinScenes, StudyScenesOnTheirGround) {
  const Bounds forge = content_bounds(builtin_scene("forge"));  // the roof overhangs the 8.4 x 6.2 m walls
  expect_near(forge.min, {-4.699065f, 0, -3.4f});
  expect_near(forge.max, {4.699065f, 4.771026f, 3.4f});
  const Bounds creature = content_bounds(builtin_scene("creature"));  // 3.6 m from tail to snout, paws in the ground
  expect_near(creature.min, {-1.8f, -0.023702f, -0.604484f});
  expect_near(creature.max, {1.8f, 1.207981f, 0.970953f});
  const Bounds village = content_bounds(builtin_scene("village"));
  expect_near(village.min, {-17, 0, -13.536139f});  // roofs overhang the end walls by 0.4 m
  expect_near(village.max, {17.8f, 10.256848f, 13.536139f});
}

TEST(BuiltinScenes, UnknownNameIsAnError) {
  EXPECT_THROW(builtin_scene("sponza"), std::invalid_argument);
  EXPECT_EQ(find_builtin_scene("sponza"), nullptr);
}

}  // namespace
}  // namespace aolab
