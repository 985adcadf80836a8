// Cosine-weighted ray directions: a Hammersley point set mapped onto the unit disk and lifted to
// the hemisphere (Malley's method), so the directions stratify projected solid angle. Each pixel
// shifts the set by its own toroidal offset (Cranley-Patterson rotation): low discrepancy within a
// pixel, no shared pattern across pixels, and the same directions on every run.
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace aolab {

class HemisphereSamples {
 public:
  explicit HemisphereSamples(int count);

  int count() const { return static_cast<int>(points_.size()); }
  // Direction `index` about +Z, for the pixel whose offset is `rotation` (in [0, 1)^2).
  glm::vec3 direction(int index, glm::vec2 rotation) const;

 private:
  std::vector<glm::vec2> points_;
};

// The toroidal offset of pixel (x, y): a hash, so it depends on nothing but the coordinates.
glm::vec2 pixel_rotation(int x, int y);

// A right-handed orthonormal basis whose third column is `normal` (unit length).
glm::mat3 tangent_frame(glm::vec3 normal);

}  // namespace aolab
