// One worker thread's tracer: the visibility of a surface point from the reference's rays (its
// HemisphereSamples about the normal, shifted by the pixel's rotation, of length R from
// ray_origin), whatever they are traced against.
#pragma once

#include "reference/pixel_geometry.hpp"

namespace aolab {

class PixelTracer {
 public:
  virtual ~PixelTracer() = default;
  virtual float visibility(const SurfacePoint& surface, glm::vec2 rotation) = 0;
};

}  // namespace aolab
