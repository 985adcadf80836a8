// Triangle meshes in world space, one albedo each: all a screen-space AO study needs of a scene.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace aolab {

struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;  // triangles
  glm::vec3 albedo{0.8f};
};

struct Scene {
  std::string name;
  std::vector<Mesh> meshes;

  std::size_t triangle_count() const;
};

// Primitives, built directly in world space. Boxes have flat faces; spheres are smooth.
Mesh make_plane(const std::string& name, glm::vec3 center, glm::vec2 size, glm::vec3 albedo);
Mesh make_box(const std::string& name, glm::vec3 center, glm::vec3 size, glm::vec3 albedo);
Mesh make_sphere(const std::string& name, glm::vec3 center, float radius, glm::vec3 albedo, int rings = 24);

}  // namespace aolab
