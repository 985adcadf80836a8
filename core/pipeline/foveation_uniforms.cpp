#include "pipeline/foveation_uniforms.hpp"

#include <glm/glm.hpp>

namespace aolab {
namespace {

constexpr float kPi = 3.14159265358979f;

// As view_position (common/view_space.glsl) at depth 1: the ray is (p * scale + shift, -1).
glm::vec4 pixel_to_ray(const glm::mat4& projection, int target_width, int target_height) {
  const glm::vec2 focal(projection[0][0], projection[1][1]);
  const glm::vec2 offset(projection[2][0], projection[2][1]);
  const glm::vec2 scale = 2.0f / (glm::vec2(target_width, target_height) * focal);
  const glm::vec2 shift = (offset - 1.0f) / focal;
  return {scale, shift};
}

}  // namespace

std::array<Uniform, 3> foveation_uniforms(const Foveation* foveation, const Camera& camera, int target_width,
                                          int target_height, const PixelRectangle& visible) {
  const glm::vec4 pixel_ray = pixel_to_ray(camera.projection, target_width, target_height);
  if (!foveation)  // past every eccentricity (at most pi) the fraction is 1: every tap runs
    return {{{"u_fovea_pixel_ray", pixel_ray}, {"u_fovea_direction", glm::vec3(0, 0, -1)},
             {"u_foveation", glm::vec3(kPi, 2 * kPi, 1)}}};
  const glm::vec2 center_pixel =
      glm::vec2(visible.x, visible.y) + foveation->center * glm::vec2(visible.width, visible.height);
  const glm::vec2 scale(pixel_ray.x, pixel_ray.y), shift(pixel_ray.z, pixel_ray.w);
  const glm::vec3 center_ray = glm::normalize(glm::vec3(center_pixel * scale + shift, -1.0f));
  const glm::vec3 angles(glm::radians(foveation->inner_deg), glm::radians(foveation->outer_deg), foveation->min_fraction);
  return {{{"u_fovea_pixel_ray", pixel_ray}, {"u_fovea_direction", center_ray}, {"u_foveation", angles}}};
}

}  // namespace aolab
