#include "pipeline/loaded_scene.hpp"

#include "pipeline/content_hash.hpp"

#include <span>
#include <utility>

namespace aolab {

namespace {

std::string draws_hash(const Scene& scene) {
  ContentHash hash;
  for (const Mesh& mesh : scene.meshes) {
    hash.add_bytes(std::span(mesh.positions));
    hash.add_bytes(std::span(mesh.normals));
    hash.add_bytes(std::span(mesh.indices));
    hash.add_value(mesh.albedo);
  }
  return hash.hex();
}

}  // namespace

LoadedScene::LoadedScene(Scene loaded) : scene(std::move(loaded)), content_hash(draws_hash(scene)) {}

}  // namespace aolab
