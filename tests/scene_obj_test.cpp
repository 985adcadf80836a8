// OBJ files through tinyobjloader, and the bunny scene built from Debian's copy of the bunny.
#include "scene/builtin_scenes.hpp"
#include "scene/obj_loader.hpp"
#include "scene/scene_error.hpp"
#include "scene/study_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kQuad = "v 0 0 0\nv 0 0 1\nv 1 0 1\nv 1 0 0\nf 1 2 3 4\n";

std::string load_error(const fs::path& file) {
  try {
    load_obj(file);
  } catch (const SceneError& error) {
    return error.what();
  }
  ADD_FAILURE() << file << " loaded without an error";
  return "";
}

TEST(Obj, PolygonsAreTriangulatedAndNormalsComputed) {
  const std::vector<Mesh> meshes = load_obj(write_file(temp_dir() / "quad.obj", kQuad));
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].name, "quad");
  EXPECT_EQ(meshes[0].triangle_count(), 2u);
  EXPECT_EQ(meshes[0].positions.size(), 4u);
  for (glm::vec3 normal : meshes[0].normals) EXPECT_EQ(normal, glm::vec3(0, 1, 0));
  EXPECT_EQ(meshes[0].albedo, glm::vec3(0.8f));
}

TEST(Obj, MaterialsGiveAlbedoAndSplitMeshes) {
  const fs::path folder = temp_dir();
  write_file(folder / "paint.mtl", "newmtl red\nKd 0.8 0.1 0.1\nnewmtl blue\nKd 0.1 0.1 0.8\n");
  const std::vector<Mesh> meshes = load_obj(write_file(
      folder / "two.obj", "mtllib paint.mtl\n" + kQuad + "vn 0 1 0\no top\nusemtl red\nf 1//1 2//1 3//1\nusemtl blue\nf 1//1 3//1 4//1\n"));
  ASSERT_EQ(meshes.size(), 3u);  // the untextured quad, then top's two materials
  EXPECT_EQ(meshes[1].name, "top/red");
  EXPECT_EQ(meshes[1].albedo, glm::vec3(0.8f, 0.1f, 0.1f));
  EXPECT_EQ(meshes[2].name, "top/blue");
  EXPECT_EQ(meshes[2].triangle_count(), 1u);
}

TEST(Obj, MissingFile) {
  const fs::path file = temp_dir() / "absent.obj";
  EXPECT_EQ(load_error(file), file.string() + ": error: cannot read file");
}

TEST(Obj, FaceBeyondTheVertices) {
  const fs::path file = write_file(temp_dir() / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  EXPECT_EQ(load_error(file), file.string() + ":4: error: face refers to vertex 9, but the file has 3");
}

TEST(Obj, NegativeIndexBeforeTheFirstVertex) {
  const fs::path file = write_file(temp_dir() / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -5\n");
  EXPECT_EQ(load_error(file), file.string() + ":4: error: face refers to vertex -5, but only 3 precede the face");
}

TEST(Obj, NegativeIndicesCountBackFromTheirLine) {
  const fs::path file = write_file(temp_dir() / "relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  ASSERT_EQ(load_obj(file).size(), 1u);
  EXPECT_EQ(load_obj(file)[0].positions[2], glm::vec3(0, 1, 0));
}

TEST(Obj, IndexBeyondAnIntegerAndIndexZero) {
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n";
  const fs::path huge = write_file(temp_dir() / "huge.obj", triangle + "f 1 2 2147483648\n");
  EXPECT_EQ(load_error(huge), huge.string() + ":5: error: face refers to vertex 2147483648, but the file has 3");
  const fs::path normal = write_file(temp_dir() / "normal.obj", triangle + "f 1//1 2//1 3//2\n");
  EXPECT_EQ(load_error(normal), normal.string() + ":5: error: face refers to normal 2, but the file has 1");
  const fs::path zero = write_file(temp_dir() / "zero.obj", triangle + "f 0 1 2\n");
  EXPECT_EQ(load_error(zero), zero.string() + ":5: error: face refers to vertex 0; OBJ indices start at 1");
  const fs::path word = write_file(temp_dir() / "word.obj", triangle + "f 1 2 x\n");
  EXPECT_EQ(load_error(word), word.string() + ":5: error: face vertex index 'x' is not an integer in range");
}

TEST(Bunny, IsTheStanfordBunnyOnAFloor) {
  if (!fs::exists(kBunnyObj)) GTEST_SKIP() << kBunnyObj << " is not installed (scripts/install-deps.sh installs it)";
  const Scene bunny = builtin_scene("bunny");
  EXPECT_EQ(bunny.triangle_count(), 69666u + 2u);
  EXPECT_EQ(bunny.bounds().min.y, 0.0f);  // resting on the floor
  EXPECT_NEAR(bunny.bounds().max.y, 1.98247f, 1e-4f);
}

}  // namespace
}  // namespace aolab::test
