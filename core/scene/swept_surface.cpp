#include "scene/swept_surface.hpp"

#include "scene/mesh_ops.hpp"

#include <glm/geometric.hpp>

namespace aolab {

std::vector<SpineFrame> spine_frames(std::span<const glm::vec3> points, glm::vec3 up) {
  std::vector<SpineFrame> frames;
  glm::vec3 normal = up;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::vec3 before = points[i > 0 ? i - 1 : i];
    const glm::vec3 after = points[i + 1 < points.size() ? i + 1 : i];
    const glm::vec3 tangent = glm::normalize(after - before);
    normal = glm::normalize(normal - glm::dot(normal, tangent) * tangent);
    frames.push_back({points[i], tangent, normal, glm::cross(tangent, normal)});
  }
  return frames;
}

Mesh make_swept_surface(const SweptSurface& surface) {
  Mesh mesh;
  const auto segments = static_cast<std::uint32_t>(surface.segments);
  auto pointed = [&](int ring) {
    return (ring == 0 && surface.pointed_start) || (ring == surface.rings && surface.pointed_end);
  };
  std::vector<std::uint32_t> row_start;
  for (int ring = 0; ring <= surface.rings; ++ring) {
    row_start.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
    for (int segment = 0; segment < (pointed(ring) ? 1 : surface.segments); ++segment)
      mesh.positions.push_back(surface.position(ring, segment));
  }
  auto vertex = [&](int ring, std::uint32_t segment) {
    return pointed(ring) ? row_start[ring] : row_start[ring] + segment % segments;
  };
  for (int ring = 0; ring < surface.rings; ++ring)
    for (std::uint32_t j = 0; j < segments; ++j) {
      const std::uint32_t a = vertex(ring, j), b = vertex(ring, j + 1), c = vertex(ring + 1, j), d = vertex(ring + 1, j + 1);
      if (a != b) mesh.indices.insert(mesh.indices.end(), {a, b, d});
      if (c != d) mesh.indices.insert(mesh.indices.end(), {a, d, c});
    }
  compute_normals(mesh);
  return mesh;
}

}  // namespace aolab
