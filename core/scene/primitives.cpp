#include "scene/scene.hpp"

#include <glm/gtc/constants.hpp>

namespace aolab {

std::size_t Scene::triangle_count() const {
  std::size_t count = 0;
  for (const Mesh& mesh : meshes) count += mesh.indices.size() / 3;
  return count;
}

namespace {

// Appends the quad corner, corner + u, corner + u + v, corner + v facing along cross(u, v).
void add_quad(Mesh& mesh, glm::vec3 corner, glm::vec3 u, glm::vec3 v) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  const glm::vec3 normal = glm::normalize(glm::cross(u, v));
  for (glm::vec3 p : {corner, corner + u, corner + u + v, corner + v}) {
    mesh.positions.push_back(p);
    mesh.normals.push_back(normal);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
}

}  // namespace

Mesh make_plane(const std::string& name, glm::vec3 center, glm::vec2 size, glm::vec3 albedo) {
  Mesh mesh{name, {}, {}, {}, albedo};
  const glm::vec3 half(size.x * 0.5f, 0.0f, size.y * 0.5f);
  add_quad(mesh, center - half, {0, 0, size.y}, {size.x, 0, 0});
  return mesh;
}

Mesh make_box(const std::string& name, glm::vec3 center, glm::vec3 size, glm::vec3 albedo) {
  Mesh mesh{name, {}, {}, {}, albedo};
  const glm::vec3 lo = center - size * 0.5f;
  const glm::vec3 x(size.x, 0, 0), y(0, size.y, 0), z(0, 0, size.z);
  add_quad(mesh, lo, y, x);          // -z
  add_quad(mesh, lo + z, x, y);      // +z
  add_quad(mesh, lo, z, y);          // -x
  add_quad(mesh, lo + x, y, z);      // +x
  add_quad(mesh, lo, x, z);          // -y
  add_quad(mesh, lo + y, z, x);      // +y
  return mesh;
}

Mesh make_sphere(const std::string& name, glm::vec3 center, float radius, glm::vec3 albedo, int rings) {
  Mesh mesh{name, {}, {}, {}, albedo};
  const int segments = 2 * rings;
  for (int ring = 0; ring <= rings; ++ring) {
    const float theta = glm::pi<float>() * static_cast<float>(ring) / static_cast<float>(rings);
    for (int segment = 0; segment <= segments; ++segment) {
      const float phi = glm::two_pi<float>() * static_cast<float>(segment) / static_cast<float>(segments);
      const glm::vec3 normal(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      mesh.positions.push_back(center + radius * normal);
      mesh.normals.push_back(normal);
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t ring = 0; ring < static_cast<std::uint32_t>(rings); ++ring)
    for (std::uint32_t segment = 0; segment < static_cast<std::uint32_t>(segments); ++segment) {
      const std::uint32_t a = ring * row + segment, b = a + row;
      for (std::uint32_t i : {a, a + 1, b, a + 1, b + 1, b}) mesh.indices.push_back(i);
    }
  return mesh;
}

}  // namespace aolab
