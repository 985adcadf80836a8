#include "scene/primitives.hpp"

#include "scene/lathe.hpp"
#include "scene/mesh_ops.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <vector>

namespace aolab {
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

// Appends the triangle a, b, c facing along cross(b - a, c - a).
void add_flat_triangle(Mesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
  for (glm::vec3 p : {a, b, c}) {
    mesh.positions.push_back(p);
    mesh.normals.push_back(normal);
  }
  for (std::uint32_t i : {0u, 1u, 2u}) mesh.indices.push_back(base + i);
}

}  // namespace

Mesh make_plane(glm::vec2 size) {
  Mesh mesh;
  const glm::vec3 half(size.x * 0.5f, 0.0f, size.y * 0.5f);
  add_quad(mesh, -half, {0, 0, size.y}, {size.x, 0, 0});
  return mesh;
}

Mesh make_box(glm::vec3 size) {
  Mesh mesh;
  const glm::vec3 lo = -size * 0.5f;
  const glm::vec3 x(size.x, 0, 0), y(0, size.y, 0), z(0, 0, size.z);
  add_quad(mesh, lo, y, x);          // -z
  add_quad(mesh, lo + z, x, y);      // +z
  add_quad(mesh, lo, z, y);          // -x
  add_quad(mesh, lo + x, y, z);      // +x
  add_quad(mesh, lo, x, z);          // -y
  add_quad(mesh, lo + y, z, x);      // +y
  return mesh;
}

Mesh make_sphere(float radius, int rings) {
  std::vector<ProfilePoint> profile;
  for (int ring = 0; ring <= rings; ++ring) {
    const float theta = glm::pi<float>() * static_cast<float>(ring) / static_cast<float>(rings);
    const glm::vec2 normal(std::sin(theta), -std::cos(theta));
    profile.push_back({radius * normal, normal});
  }
  return make_lathe(profile, 2 * rings);
}

Mesh make_cylinder(float radius, float height, int segments) {
  const float h = height * 0.5f;
  const glm::vec2 outline[] = {{0, -h}, {radius, -h}, {radius, h}, {0, h}};
  return make_lathe(flat_profile(outline), segments);
}

Mesh make_cone(float radius, float height, int segments) {
  const glm::vec2 outline[] = {{0, 0}, {radius, 0}, {0, height}};
  return make_lathe(flat_profile(outline), segments);
}

Mesh make_prism(glm::vec3 size) {
  Mesh mesh;
  const glm::vec3 half = size * 0.5f;
  const glm::vec3 width(size.x, 0, 0);
  add_quad(mesh, {-half.x, -half.y, -half.z}, width, {0, 0, size.z});               // bottom
  add_quad(mesh, {-half.x, -half.y, half.z}, width, {0, size.y, -half.z});          // front slope
  add_quad(mesh, {half.x, -half.y, -half.z}, -width, {0, size.y, half.z});          // back slope
  add_flat_triangle(mesh, {-half.x, -half.y, -half.z}, {-half.x, -half.y, half.z}, {-half.x, half.y, 0});
  add_flat_triangle(mesh, {half.x, -half.y, half.z}, {half.x, -half.y, -half.z}, {half.x, half.y, 0});
  return mesh;
}

Mesh make_torus(float radius, float tube_radius, int segments, int sides) {
  std::vector<ProfilePoint> profile;
  for (int side = 0; side <= sides; ++side) {
    const float psi = glm::two_pi<float>() * static_cast<float>(side) / static_cast<float>(sides);
    const glm::vec2 normal(std::cos(psi), std::sin(psi));
    profile.push_back({glm::vec2(radius, 0) + tube_radius * normal, normal});
  }
  return make_lathe(profile, segments);
}

void add_box(Mesh& into, glm::vec3 center, glm::vec3 size, glm::vec3 rotate_deg) {
  append(into, make_box(size), placement(center, rotate_deg));
}

}  // namespace aolab
