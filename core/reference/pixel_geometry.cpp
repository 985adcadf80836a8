#include "reference/pixel_geometry.hpp"

#include "reference/row_scheduler.hpp"

namespace aolab {

PixelGeometry::PixelGeometry(const Camera& camera, int width, int height)
    : inverse_projection_(glm::inverse(camera.projection)),
      inverse_view_(glm::inverse(camera.view)),
      width_(static_cast<float>(width)),
      height_(static_cast<float>(height)) {}

glm::vec3 PixelGeometry::position(int x, int y, float depth) const {
  const glm::vec2 ndc{(x + 0.5f) / width_ * 2.0f - 1.0f, (y + 0.5f) / height_ * 2.0f - 1.0f};
  const glm::vec4 far_point = inverse_projection_ * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 view_direction = glm::vec3(far_point) / far_point.w;
  const glm::vec3 view_position = view_direction * (depth / -view_direction.z);
  return glm::vec3(inverse_view_ * glm::vec4(view_position, 1.0f));
}

SurfacePoint PixelGeometry::point(const RayScene& rays, int x, int y, float depth) const {
  const glm::vec3 position = this->position(x, y, depth);
  const glm::vec3 direction = glm::normalize(position - eye());
  glm::vec3 normal = -direction;  // when the ray misses the rasterized triangle by a rounding error
  if (const auto hit = rays.hit_normal(eye(), direction, 2.0f * glm::length(position - eye()))) normal = *hit;
  return {position, glm::dot(normal, direction) > 0.0f ? -normal : normal, depth};
}

float surface_offset(float depth) { return 1e-4f + 2e-4f * depth; }

bool is_sky(float depth, const Camera& camera) { return !(depth < camera.far * 0.9999f); }

std::vector<std::optional<SurfacePoint>> surface_points(const RayScene& rays, const Camera& camera, const Image& depth) {
  const PixelGeometry geometry(camera, depth.width, depth.height);
  std::vector<std::optional<SurfacePoint>> points(depth.pixels.size());
  trace_rows(depth.height, {}, [&] {
    return [&](int y) {
      for (int x = 0; x < depth.width; ++x)
        if (const float z = depth.at(x, y); !is_sky(z, camera))
          points[static_cast<std::size_t>(y) * depth.width + x] = geometry.point(rays, x, y, z);
    };
  });
  return points;
}

}  // namespace aolab
