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

namespace {

glm::vec3 facing(glm::vec3 normal, glm::vec3 eye_direction) {
  return glm::dot(normal, eye_direction) > 0.0f ? -normal : normal;
}

}  // namespace

SurfacePoint PixelGeometry::point(const RayScene& rays, int x, int y, float depth) const {
  const glm::vec3 position = this->position(x, y, depth);
  const glm::vec3 direction = glm::normalize(position - eye());
  glm::vec3 normal = -direction;  // when the ray misses the rasterized triangle by a rounding error
  if (const auto hit = rays.nearest_hit(eye(), direction, 0.0f, 2.0f * glm::length(position - eye()))) normal = hit->normal;
  return {position, facing(normal, direction), depth};
}

std::optional<SurfacePoint> PixelGeometry::second_point(const RayScene& rays, int x, int y, float depth,
                                                        float min_separation, float far) const {
  // View depth grows linearly along the eye ray: distance = depth * metres_per_depth.
  const float start = depth + min_separation;
  const glm::vec3 offset = position(x, y, start) - eye();
  const float metres_per_depth = glm::length(offset) / start;
  const glm::vec3 direction = offset / glm::length(offset);
  const auto hit = rays.nearest_hit(eye(), direction, start * metres_per_depth, far * metres_per_depth);
  if (!hit) return std::nullopt;
  const float second_depth = hit->distance / metres_per_depth;
  return SurfacePoint{position(x, y, second_depth), facing(hit->normal, direction), second_depth};
}

float surface_offset(float depth) { return 1e-4f + 2e-4f * depth; }

bool is_sky(float depth, const Camera& camera) { return !(depth < camera.far * 0.9999f); }

namespace {

// `point(x, y, depth)` for every pixel of `depth` that is not sky, on every core.
template <typename PointOf>
SurfaceLayer points_of(const Camera& camera, const Image& depth, const PointOf& point) {
  SurfaceLayer points(depth.pixels.size());
  trace_rows(depth.height, {}, [&] {
    return [&](int y) {
      for (int x = 0; x < depth.width; ++x)
        if (const float z = depth.at(x, y); !is_sky(z, camera))
          points[static_cast<std::size_t>(y) * depth.width + x] = point(x, y, z);
    };
  });
  return points;
}

}  // namespace

SurfaceLayer surface_points(const RayScene& rays, const Camera& camera, const Image& depth) {
  const PixelGeometry geometry(camera, depth.width, depth.height);
  return points_of(camera, depth, [&](int x, int y, float z) { return geometry.point(rays, x, y, z); });
}

SurfaceLayer second_layer_points(const RayScene& rays, const Camera& camera, const Image& depth, float min_separation) {
  const PixelGeometry geometry(camera, depth.width, depth.height);
  return points_of(camera, depth, [&](int x, int y, float z) {
    return geometry.second_point(rays, x, y, z, min_separation, camera.far);
  });
}

}  // namespace aolab
