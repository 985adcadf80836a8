#include "reference/height_field.hpp"

#include <algorithm>
#include <cmath>

namespace aolab {

namespace {

// Two pixels' planes, extended to one eye ray, closer than this share of its depth are one surface
// bending (a tessellated curve's facets meet within a pixel); farther, one surface hides another.
constexpr float kContinuousDepth = 0.02f;

}  // namespace

HeightField::HeightField(const std::vector<const SurfaceLayer*>& layers, const Camera& camera, int width, int height)
    : view_(camera.view), projection_(camera.projection), near_(camera.near), width_(width), height_(height) {
  const glm::mat3 rotation(camera.view);
  for (const SurfaceLayer* points : layers) {
    Planes& planes = layers_.emplace_back(points->size(), glm::vec4(0.0f));
    for (std::size_t i = 0; i < points->size(); ++i) {
      const std::optional<SurfacePoint>& point = (*points)[i];
      if (!point) continue;
      const glm::vec3 position = glm::vec3(camera.view * glm::vec4(point->position, 1.0f));
      const glm::vec3 normal = rotation * point->normal;
      planes[i] = glm::vec4(normal, glm::dot(normal, position));
    }
  }
}

glm::vec2 HeightField::to_pixels(glm::vec3 view_point) const {
  const glm::vec4 clip = projection_ * glm::vec4(view_point, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return (ndc * 0.5f + 0.5f) * glm::vec2(width_, height_);
}

std::optional<float> HeightField::surface_depth(const Planes& layer, glm::vec3 point, int x, int y) const {
  const glm::vec4 plane = layer[static_cast<std::size_t>(y) * width_ + x];
  const float side = glm::dot(glm::vec3(plane), point);
  // A visible plane has n . p < 0 along every eye ray that meets it; zero on sky.
  if (!(plane.w < 0.0f && side < 0.0f)) return std::nullopt;
  // The eye ray through `point` meets the plane at `point` scaled by w / (n . point).
  return plane.w / side * -point.z;
}

float HeightField::depth_behind(const Planes& layer, glm::vec3 point, glm::vec2 pixel, int x, int y) const {
  const float depth = -point.z;
  const std::optional<float> own = surface_depth(layer, point, x, y);
  if (!own) return 0.0f;
  float behind = depth - *own;
  if (!(behind > 1e-5f * depth)) return 0.0f;  // in front, within float rounding
  // The neighbours nearest the point, across the two edges and the corner of the pixel's square.
  const int side_x = pixel.x - static_cast<float>(x) < 0.5f ? x - 1 : x + 1;
  const int side_y = pixel.y - static_cast<float>(y) < 0.5f ? y - 1 : y + 1;
  for (const glm::ivec2 neighbour : {glm::ivec2(side_x, y), glm::ivec2(x, side_y), glm::ivec2(side_x, side_y)}) {
    if (neighbour.x < 0 || neighbour.y < 0 || neighbour.x >= width_ || neighbour.y >= height_) continue;
    const std::optional<float> other = surface_depth(layer, point, neighbour.x, neighbour.y);
    // A plane that far from this one there is another surface: a silhouette, not a bend.
    if (other && std::abs(*other - *own) < kContinuousDepth * *own) behind = std::min(behind, depth - *other);
  }
  return behind > 1e-5f * depth ? behind : 0.0f;
}

bool HeightField::blocks(glm::vec3 point, glm::vec2 pixel, int x, int y, float thickness) const {
  return std::any_of(layers_.begin(), layers_.end(), [&](const Planes& layer) {
    const float behind = depth_behind(layer, point, pixel, x, y);
    return behind > 0.0f && behind < thickness;
  });
}

std::optional<float> HeightField::first_hit(glm::vec3 origin, glm::vec3 direction, float length, float thickness,
                                            float step_px) const {
  float end = length;
  if (direction.z > 0.0f) end = std::min(end, (-near_ - origin.z) / direction.z);  // toward the eye
  if (!(end > 0.0f)) return std::nullopt;
  const glm::vec3 last = origin + direction * end;
  const glm::vec2 first_pixel = to_pixels(origin), last_pixel = to_pixels(last);
  const int steps = std::max(1, static_cast<int>(std::ceil(glm::length(last_pixel - first_pixel) / step_px)));
  // Uniform steps on screen; the view-space point of each follows from interpolating 1/w and
  // point/w linearly there (w = view depth), as perspective-correct interpolation does.
  const float first_w = -origin.z, last_w = -last.z;
  for (int step = 1; step <= steps; ++step) {
    const float u = static_cast<float>(step) / static_cast<float>(steps);
    const glm::vec2 pixel = glm::mix(first_pixel, last_pixel, u);
    const int x = static_cast<int>(std::floor(pixel.x)), y = static_cast<int>(std::floor(pixel.y));
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return std::nullopt;
    const float inverse_w = glm::mix(1.0f / first_w, 1.0f / last_w, u);
    const glm::vec3 point = glm::mix(origin / first_w, last / last_w, u) / inverse_w;
    if (blocks(point, pixel, x, y, thickness)) return glm::distance(point, origin);
  }
  return std::nullopt;
}

}  // namespace aolab
