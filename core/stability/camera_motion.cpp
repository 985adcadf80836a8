#include "stability/camera_motion.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace aolab {

double halton(int index, int base) {
  double result = 0, scale = 1.0 / base;
  for (; index > 0; index /= base, scale /= base) result += scale * (index % base);
  return result;
}

glm::vec2 jitter_offset(int frame) {
  return {static_cast<float>(halton(frame + 1, 2) - 0.5), static_cast<float>(halton(frame + 1, 3) - 0.5)};
}

CameraConfig orbited(const CameraConfig& camera, float degrees) {
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0));
  CameraConfig result = camera;
  result.eye = camera.target + glm::vec3(turn * glm::vec4(camera.eye - camera.target, 0.0f));
  return result;
}

}  // namespace aolab
