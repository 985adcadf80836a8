// The surface a G-buffer pixel stands for, and the rays every reference casts from it: the point is
// the pixel's rasterized depth unprojected at its centre, the normal the geometric normal of the
// triangle an eye ray through that centre hits first (the one the rasterizer drew there). Its
// second layer, as the G-buffer peels it, is the nearest surface on that eye ray at least
// min_separation of view depth behind the first: found by Embree on the same ray, so it is exact at
// the pixel centre and comes with its triangle's geometric normal, as the first layer does.
#pragma once

#include "image/image.hpp"
#include "reference/ray_scene.hpp"

#include <aolab/host.hpp>

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace aolab {

struct SurfacePoint {
  glm::vec3 position;  // world space
  glm::vec3 normal;    // geometric, unit, facing the camera
  float depth;         // linear view depth, metres
};

class PixelGeometry {
 public:
  PixelGeometry(const Camera& camera, int width, int height);

  glm::vec3 eye() const { return glm::vec3(inverse_view_[3]); }
  // The world-space point at linear view depth `depth` on the eye ray through the centre of (x, y).
  glm::vec3 position(int x, int y, float depth) const;
  SurfacePoint point(const RayScene& rays, int x, int y, float depth) const;
  // The second layer behind the first layer's `depth`; empty where there is none before `far`.
  std::optional<SurfacePoint> second_point(const RayScene& rays, int x, int y, float depth, float min_separation,
                                           float far) const;

 private:
  glm::mat4 inverse_projection_;
  glm::mat4 inverse_view_;
  float width_;
  float height_;
};

// The pixel's surface layers, rows bottom to top as the image; empty where a pixel has none.
using SurfaceLayer = std::vector<std::optional<SurfacePoint>>;

// Far enough above the surface that the depth buffer's rounding cannot put the origin below it.
float surface_offset(float depth);

// Where every ray of a surface point starts: just above it, along its normal.
inline glm::vec3 ray_origin(const SurfacePoint& surface) {
  return surface.position + surface.normal * surface_offset(surface.depth);
}

bool is_sky(float depth, const Camera& camera);

// The surface point of every pixel of `depth`, rows bottom to top as the image; empty on sky.
// Computed on every core.
SurfaceLayer surface_points(const RayScene& rays, const Camera& camera, const Image& depth);
// The second layer of every pixel of `depth` (see PixelGeometry::second_point). Computed on every core.
SurfaceLayer second_layer_points(const RayScene& rays, const Camera& camera, const Image& depth, float min_separation);

}  // namespace aolab
