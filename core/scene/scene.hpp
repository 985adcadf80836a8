// Triangle meshes in world space, one albedo each, with the viewpoints and camera paths that frame
// them: all a screen-space AO study needs of a scene.
#pragma once

#include "scene/camera_path.hpp"
#include "scene/viewpoint.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace aolab {

struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from the normals' side
  glm::vec3 albedo{0.8f};

  std::size_t triangle_count() const { return indices.size() / 3; }
};

// An axis-aligned box; empty (min > max) until a point is added.
struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};

  void add(glm::vec3 point) {
    min = glm::min(min, point);
    max = glm::max(max, point);
  }
  bool empty() const { return min.x > max.x; }
};

struct Scene {
  std::string name;
  std::vector<Mesh> meshes;
  std::vector<Viewpoint> views;  // the first is the scene's default view
  std::vector<CameraPath> paths;

  std::size_t triangle_count() const;
  Bounds bounds() const;
};

}  // namespace aolab
