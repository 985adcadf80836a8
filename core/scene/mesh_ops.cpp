#include "scene/mesh_ops.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <utility>

namespace aolab {

namespace {

// A rotation about one axis (0 = x, 1 = y, 2 = z), exact for multiples of 90 degrees so that
// walls turned by right angles stay exactly where they were meant to be.
glm::mat4 axis_rotation(int axis, float degrees) {
  const double turn = std::remainder(static_cast<double>(degrees), 360.0);
  double cosine = std::cos(glm::radians(turn)), sine = std::sin(glm::radians(turn));
  if (std::fmod(turn, 90.0) == 0.0) {
    cosine = std::round(cosine);
    sine = std::round(sine);
  }
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // the plane the rotation turns, u towards v
  glm::mat4 rotation(1);
  rotation[u][u] = static_cast<float>(cosine);
  rotation[u][v] = static_cast<float>(sine);
  rotation[v][u] = static_cast<float>(-sine);
  rotation[v][v] = static_cast<float>(cosine);
  return rotation;
}

}  // namespace

glm::mat4 placement(glm::vec3 translate, glm::vec3 rotate_deg, glm::vec3 scale) {
  return glm::translate(glm::mat4(1), translate) * axis_rotation(2, rotate_deg.z) * axis_rotation(1, rotate_deg.y) *
         axis_rotation(0, rotate_deg.x) * glm::scale(glm::mat4(1), scale);
}

void append(Mesh& into, const Mesh& part, const glm::mat4& transform) {
  const auto base = static_cast<std::uint32_t>(into.positions.size());
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(transform)));
  for (glm::vec3 p : part.positions) into.positions.push_back(glm::vec3(transform * glm::vec4(p, 1.0f)));
  for (glm::vec3 n : part.normals) into.normals.push_back(glm::normalize(normal_matrix * n));
  const bool mirrored = glm::determinant(glm::mat3(transform)) < 0.0f;
  for (std::size_t i = 0; i < part.indices.size(); i += 3) {
    std::uint32_t a = part.indices[i], b = part.indices[i + 1], c = part.indices[i + 2];
    if (mirrored) std::swap(b, c);
    for (std::uint32_t index : {a, b, c}) into.indices.push_back(base + index);
  }
}

Mesh placed(std::string name, glm::vec3 albedo, const Mesh& shape, const glm::mat4& transform) {
  Mesh mesh{std::move(name), {}, {}, {}, albedo};
  append(mesh, shape, transform);
  return mesh;
}

void compute_normals(Mesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), glm::vec3(0));
  for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
    const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    // The cross product's length is twice the triangle's area: the weight.
    const glm::vec3 face = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    for (std::uint32_t index : {a, b, c}) mesh.normals[index] += face;
  }
  for (glm::vec3& normal : mesh.normals) {
    const float length = glm::length(normal);
    normal = length > 0.0f ? normal / length : glm::vec3(0, 1, 0);
  }
}

void compute_flat_normals(Mesh& mesh) {
  std::vector<glm::vec3> corners;
  for (std::uint32_t index : mesh.indices) corners.push_back(mesh.positions[index]);
  mesh.positions = std::move(corners);
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = static_cast<std::uint32_t>(i);
  compute_normals(mesh);
}

Bounds mesh_bounds(const Mesh& mesh) {
  Bounds bounds;
  for (glm::vec3 p : mesh.positions) bounds.add(p);
  return bounds;
}

}  // namespace aolab
