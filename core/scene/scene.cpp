#include "scene/scene.hpp"

#include "scene/mesh_ops.hpp"

namespace aolab {

std::size_t Scene::triangle_count() const {
  std::size_t count = 0;
  for (const Mesh& mesh : meshes) count += mesh.triangle_count();
  return count;
}

Bounds Scene::bounds() const {
  Bounds bounds;
  for (const Mesh& mesh : meshes) {
    const Bounds part = mesh_bounds(mesh);
    if (part.empty()) continue;
    bounds.add(part.min);
    bounds.add(part.max);
  }
  return bounds;
}

}  // namespace aolab
