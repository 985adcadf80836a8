#include "scene/lathe.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <utility>

namespace aolab {
namespace {

// The outward normal of a profile segment, for a profile with the outside on its right.
glm::vec2 segment_normal(glm::vec2 from, glm::vec2 to) {
  const glm::vec2 along = to - from;
  return glm::normalize(glm::vec2(along.y, -along.x));
}

// Winds the triangle counter-clockwise seen from the side its vertex normals face.
void add_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const glm::vec3 face = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
  if (glm::dot(face, mesh.normals[a] + mesh.normals[b] + mesh.normals[c]) < 0.0f) std::swap(b, c);
  for (std::uint32_t index : {a, b, c}) mesh.indices.push_back(index);
}

}  // namespace

Mesh make_lathe(std::span<const ProfilePoint> profile, int segments) {
  Mesh mesh;
  for (const ProfilePoint& point : profile)
    for (int segment = 0; segment <= segments; ++segment) {
      const float phi = glm::two_pi<float>() * static_cast<float>(segment) / static_cast<float>(segments);
      const glm::vec3 radial(std::cos(phi), 0.0f, std::sin(phi));
      mesh.positions.push_back(radial * point.at.x + glm::vec3(0, point.at.y, 0));
      mesh.normals.push_back(glm::normalize(radial * point.normal.x + glm::vec3(0, point.normal.y, 0)));
    }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t band = 0; band + 1 < profile.size(); ++band) {
    const ProfilePoint& lower = profile[band];
    const ProfilePoint& upper = profile[band + 1];
    if (lower.at == upper.at) continue;
    for (std::uint32_t segment = 0; segment < row - 1; ++segment) {
      const std::uint32_t a = band * row + segment, b = a + 1, c = a + row, d = c + 1;
      if (lower.at.x > 0.0f) add_triangle(mesh, a, b, d);
      if (upper.at.x > 0.0f) add_triangle(mesh, a, d, c);
    }
  }
  return mesh;
}

std::vector<ProfilePoint> flat_profile(std::span<const glm::vec2> points) {
  std::vector<ProfilePoint> profile;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const glm::vec2 normal = segment_normal(points[i], points[i + 1]);
    profile.push_back({points[i], normal});
    profile.push_back({points[i + 1], normal});
  }
  return profile;
}

std::vector<ProfilePoint> smooth_profile(std::span<const glm::vec2> points) {
  std::vector<ProfilePoint> profile;
  for (std::size_t i = 0; i < points.size(); ++i) {
    glm::vec2 normal(0);
    if (i > 0) normal += segment_normal(points[i - 1], points[i]);
    if (i + 1 < points.size()) normal += segment_normal(points[i], points[i + 1]);
    profile.push_back({points[i], glm::normalize(normal)});
  }
  return profile;
}

}  // namespace aolab
