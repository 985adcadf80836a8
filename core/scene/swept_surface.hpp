// Surfaces swept along a curved spine, for organic shapes: rings of vertices around each point of
// the spine, in frames that do not twist where the spine bends.
#pragma once

#include "scene/scene.hpp"

#include <functional>
#include <span>
#include <vector>

namespace aolab {

// tangent, normal and binormal = cross(tangent, normal) form a right-handed orthonormal frame.
struct SpineFrame {
  glm::vec3 point;
  glm::vec3 tangent;
  glm::vec3 normal;
  glm::vec3 binormal;
};

// Frames along `points` by parallel transport; the first normal is `up` made perpendicular to the
// first tangent.
std::vector<SpineFrame> spine_frames(std::span<const glm::vec3> points, glm::vec3 up);

// `rings` + 1 rows of `segments` vertices, row i segment j at position(i, j), joined around and
// along. A pointed end is one vertex, position(row, 0), closed with a fan. Positions that run
// counter-clockwise about the spine's direction give outward-facing triangles. Normals are
// computed from the faces.
struct SweptSurface {
  int rings;
  int segments;
  std::function<glm::vec3(int ring, int segment)> position;
  bool pointed_start = false;
  bool pointed_end = false;
};
Mesh make_swept_surface(const SweptSurface& surface);

}  // namespace aolab
