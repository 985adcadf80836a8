#include "stability/reprojection.hpp"

#include "reference/pixel_geometry.hpp"

#include <cmath>
#include <optional>

namespace aolab {
namespace {

// Bilinear reads of `image` at a position in pixels (centres at +0.5); empty outside the centres.
std::optional<float> bilinear(const Image& image, glm::vec2 pixel) {
  const glm::vec2 at = pixel - 0.5f;
  const int x = static_cast<int>(std::floor(at.x)), y = static_cast<int>(std::floor(at.y));
  if (x < 0 || y < 0 || x + 1 >= image.width || y + 1 >= image.height) return std::nullopt;
  const float fx = at.x - static_cast<float>(x), fy = at.y - static_cast<float>(y);
  const float bottom = image.at(x, y) * (1 - fx) + image.at(x + 1, y) * fx;
  const float top = image.at(x, y + 1) * (1 - fx) + image.at(x + 1, y + 1) * fx;
  return bottom * (1 - fy) + top * fy;
}

}  // namespace

Image reprojected_change(const Image& current, const CameraFrame& current_frame, const Image& previous,
                         const CameraFrame& previous_frame, float tolerance) {
  const PixelGeometry geometry(current_frame.camera, current.width, current.height);
  const glm::mat4 previous_projection = previous_frame.camera.projection;
  const glm::mat4 previous_view = previous_frame.camera.view;
  const glm::vec2 size(static_cast<float>(current.width), static_cast<float>(current.height));
  Image change{current.width, current.height, 1, std::vector<float>(current.pixels.size(), NAN)};
  for (int y = 0; y < current.height; ++y)
    for (int x = 0; x < current.width; ++x) {
      const float depth = current_frame.depth.at(x, y);
      if (is_sky(depth, current_frame.camera)) continue;
      const glm::vec4 view_point = previous_view * glm::vec4(geometry.position(x, y, depth), 1.0f);
      const glm::vec4 clip = previous_projection * view_point;
      if (!(clip.w > 0)) continue;
      const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size;
      const std::optional<float> seen_depth = bilinear(previous_frame.depth, pixel);
      if (!seen_depth || std::abs(*seen_depth + view_point.z) > tolerance * -view_point.z) continue;
      if (const std::optional<float> value = bilinear(previous, pixel)) change.at(x, y) = current.at(x, y) - *value;
    }
  return change;
}

}  // namespace aolab
