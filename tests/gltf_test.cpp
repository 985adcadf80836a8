// glTF 2.0 files: what a loaded file gives (hierarchy, indices, normals, albedo), the .glb round
// trip, and the message for each way a file can be bad.
#include "image/image.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/glb_writer.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_loader.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

template <class T>
std::string bytes_of(std::initializer_list<T> values) {
  std::string bytes(values.size() * sizeof(T), '\0');
  std::memcpy(bytes.data(), values.begin(), bytes.size());
  return bytes;
}

void write_binary(const fs::path& file, const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; }

// One triangle, (0, 0, 0), (1, 0, 0), (0, 1, 0), no normals, no indices.
const std::string kTriangle = bytes_of<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});

// A file with one mesh "tri" reading kTriangle from tri.bin; `nodes` and `extra` complete it.
std::string triangle_gltf(const std::string& nodes, const std::string& primitive_extra = "", const std::string& extra = "") {
  return R"({"asset": {"version": "2.0"}, "scene": 0, )" + nodes +
         R"(, "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0})" + primitive_extra + R"(}]}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "buffers": [{"uri": "tri.bin", "byteLength": 36}])" + extra + "}";
}

// `text` with the first `from` replaced by `to`; `from` must be there.
std::string with(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the test file";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

const std::string kOneNode = R"("scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}])";

fs::path triangle_file(const std::string& json) {
  const fs::path folder = temp_dir();
  write_binary(folder / "tri.bin", kTriangle);
  return write_file(folder / "model.gltf", json);
}

std::string load_error(const fs::path& file) {
  try {
    load_gltf(file);
  } catch (const SceneError& error) {
    return error.what();
  }
  ADD_FAILURE() << file << " loaded without an error";
  return "";
}

void expect_near(glm::vec3 actual, glm::vec3 expected) {
  EXPECT_NEAR(actual.x, expected.x, 1e-5f);
  EXPECT_NEAR(actual.y, expected.y, 1e-5f);
  EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

TEST(Gltf, NodesCarryTheirWholeParentChain) {
  // Node 0 moves node 1 by +10 x; node 1 turns its mesh 90 degrees about z and doubles it.
  // Node 2 places a second copy with a matrix, 5 m down -z.
  const fs::path file = triangle_file(triangle_gltf(R"("scenes": [{"nodes": [0, 2]}], "nodes": [
    {"translation": [10, 0, 0], "children": [1]},
    {"rotation": [0, 0, 0.70710678, 0.70710678], "scale": [2, 2, 2], "mesh": 0},
    {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1], "mesh": 0}])"));
  const std::vector<Mesh> meshes = load_gltf(file);
  ASSERT_EQ(meshes.size(), 2u);
  ASSERT_EQ(meshes[0].positions.size(), 3u);
  expect_near(meshes[0].positions[0], {10, 0, 0});
  expect_near(meshes[0].positions[1], {10, 2, 0});
  expect_near(meshes[0].positions[2], {8, 0, 0});
  expect_near(meshes[1].positions[1], {1, 0, -5});
  for (const Mesh& mesh : meshes) {
    EXPECT_EQ(mesh.name, "tri");
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    for (glm::vec3 normal : mesh.normals) expect_near(normal, {0, 0, 1});  // flat, computed
  }
}

TEST(Gltf, IndexedPrimitiveWithNormalsAndBaseColour) {
  const fs::path folder = temp_dir();
  const std::string positions = bytes_of<float>({0, 0, 0, 0, 0, 1, 1, 0, 1, 1, 0, 0});
  const std::string normals = bytes_of<float>({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0});
  const std::string indices = bytes_of<std::uint16_t>({0, 1, 2, 0, 2, 3});
  write_binary(folder / "quad.bin", positions + normals + indices);
  const fs::path file = write_file(folder / "quad.gltf", R"({"asset": {"version": "2.0"},
  "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"name": "quad", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 1]}}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 0, 1]},
                {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
  "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 12}],
  "buffers": [{"uri": "quad.bin", "byteLength": 108}]})");
  const std::vector<Mesh> meshes = load_gltf(file);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].triangle_count(), 2u);
  EXPECT_EQ(meshes[0].positions.size(), 4u);  // shared, not split
  EXPECT_EQ(meshes[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(meshes[0].normals[3], glm::vec3(0, 1, 0));
  expect_near(meshes[0].albedo, {0.2f, 0.4f, 0.6f});
}

TEST(Gltf, BaseColourTextureIsAveragedIntoTheAlbedo) {
  const fs::path folder = temp_dir();
  write_png(folder / "checker.png", Image{2, 2, 3, {1, 1, 1, 0, 0, 0, 0, 0, 0, 1, 1, 1}});
  write_binary(folder / "tri.bin", kTriangle);
  const fs::path file = write_file(folder / "textured.gltf",
                                   triangle_gltf(kOneNode, R"(, "material": 0)", R"(,
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 1, 1], "baseColorTexture": {"index": 0}}}],
  "textures": [{"source": 0}], "images": [{"uri": "checker.png"}])"));
  expect_near(load_gltf(file).front().albedo, {0.5f, 0.25f, 0.5f});  // half white, half black, times the factor
}

TEST(Gltf, WhatIsIgnoredIsNotedOnce) {
  const fs::path file = triangle_file(triangle_gltf(kOneNode, "", R"(, "animations": [{"channels": [], "samplers": []}])"));
  ::testing::internal::CaptureStderr();
  load_gltf(file);
  load_gltf(file);
  const std::string notes = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(notes, file.string() + ": note: animations are ignored\n");
}

TEST(Gltf, ExportedSceneLoadsBackTheSame) {
  const Scene forge = builtin_scene("forge");
  const fs::path file = temp_dir() / "forge.glb";
  write_glb(forge, file);
  const Scene loaded = load_scene(file.string());
  EXPECT_EQ(loaded.name, "forge");
  EXPECT_EQ(loaded.triangle_count(), forge.triangle_count());
  EXPECT_EQ(loaded.bounds().min, forge.bounds().min);
  EXPECT_EQ(loaded.bounds().max, forge.bounds().max);
  ASSERT_EQ(loaded.meshes.size(), forge.meshes.size());
  for (std::size_t i = 0; i < forge.meshes.size(); ++i) {
    EXPECT_EQ(loaded.meshes[i].name, forge.meshes[i].name);
    EXPECT_EQ(loaded.meshes[i].positions, forge.meshes[i].positions);
    EXPECT_EQ(loaded.meshes[i].indices, forge.meshes[i].indices);
    expect_near(loaded.meshes[i].albedo, forge.meshes[i].albedo);
  }
}

// Bad files

TEST(GltfErrors, MissingFile) {
  const fs::path file = temp_dir() / "absent.glb";
  EXPECT_EQ(load_error(file), file.string() + ": error: cannot read file");
}

TEST(GltfErrors, BrokenJson) {
  const fs::path file = write_file(temp_dir() / "broken.gltf", R"({"asset": {"version": "2.0"}, "scenes": [)");
  const std::string error = load_error(file);
  EXPECT_EQ(error.rfind(file.string() + ": error: cannot read glTF: ", 0), 0u) << error;
  EXPECT_NE(error.find("parse error at line 1, column 42"), std::string::npos) << error;
}

TEST(GltfErrors, MissingBuffer) {
  const std::string json = triangle_gltf(kOneNode);
  const fs::path file = write_file(temp_dir() / "model.gltf", json);  // no tri.bin beside it
  EXPECT_EQ(load_error(file), file.string() + ": error: cannot read glTF: File not found : tri.bin");
}

TEST(GltfErrors, TruncatedBinaryFile) {
  const fs::path file = temp_dir() / "short.glb";
  write_binary(file, "glTF\x02");
  EXPECT_EQ(load_error(file), file.string() + ": error: cannot read glTF: Too short data size for glTF Binary.");
}

TEST(GltfErrors, IndexOutOfRange) {
  const fs::path folder = temp_dir();
  write_binary(folder / "tri.bin", kTriangle + bytes_of<std::uint16_t>({0, 1, 7, 0}));
  std::string json = triangle_gltf(kOneNode, R"(, "indices": 1)");
  json = with(json, R"("bufferViews": [{"buffer": 0, "byteLength": 36}])",
              R"("bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}])");
  json = with(json, R"("max": [1, 1, 0]})", R"("max": [1, 1, 0]}, {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})");
  json = with(json, R"("uri": "tri.bin", "byteLength": 36)", R"("uri": "tri.bin", "byteLength": 44)");
  const fs::path file = write_file(folder / "model.gltf", json);
  EXPECT_EQ(load_error(file),
            file.string() + ": error: mesh 'tri' primitive 0: index 7 is out of range (the primitive has 3 vertices)");
}

TEST(GltfErrors, LinesAreNotTriangles) {
  const fs::path file = triangle_file(triangle_gltf(kOneNode, R"(, "mode": 1)"));
  EXPECT_EQ(load_error(file), file.string() + ": error: mesh 'tri' primitive 0 has mode LINES; aolab reads only TRIANGLES");
}

TEST(GltfErrors, BufferViewPastTheBuffer) {
  const fs::path file = triangle_file(
      with(triangle_gltf(kOneNode), R"([{"buffer": 0, "byteLength": 36}])", R"([{"buffer": 0, "byteLength": 360}])"));
  EXPECT_EQ(load_error(file), file.string() + ": error: buffer view 0 runs past the end of buffer 0 (36 bytes)");
}

TEST(GltfErrors, PositionsOfTheWrongType) {
  const fs::path file = triangle_file(with(triangle_gltf(kOneNode), R"("type": "VEC3")", R"("type": "VEC2")"));
  EXPECT_EQ(load_error(file), file.string() + ": error: accessor 0 must hold VEC3 of FLOAT");
}

TEST(GltfErrors, NodeCycle) {
  const fs::path file =
      triangle_file(triangle_gltf(R"("scenes": [{"nodes": [0]}], "nodes": [{"children": [1]}, {"children": [0], "mesh": 0}])"));
  EXPECT_EQ(load_error(file), file.string() + ": error: node 0 is its own ancestor");
}

}  // namespace
}  // namespace aolab::test
