// Surfaces of revolution: a profile in the (radius, height) half-plane swept around the y axis.
#pragma once

#include "scene/scene.hpp"

#include <glm/vec2.hpp>

#include <span>
#include <vector>

namespace aolab {

struct ProfilePoint {
  glm::vec2 at;      // (radius, height)
  glm::vec2 normal;  // (radial, up), unit length
};

// Bands between consecutive profile points, `segments` around. Two consecutive points at the same
// place make a crease (nothing is drawn between them); a point on the axis closes the surface with
// a fan, not with degenerate triangles.
Mesh make_lathe(std::span<const ProfilePoint> profile, int segments);

// Profiles for a polyline running bottom to top with the outside on its right, so (0, 0) -> (1, 0)
// -> (1, 1) -> (0, 1) is a capped cylinder. Flat: every segment its own normal, a crease at every
// point. Smooth: normals averaged at the points between segments.
std::vector<ProfilePoint> flat_profile(std::span<const glm::vec2> points);
std::vector<ProfilePoint> smooth_profile(std::span<const glm::vec2> points);

}  // namespace aolab
