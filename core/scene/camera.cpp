#include "scene/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace aolab {

Camera make_camera(const CameraConfig& pose, int width, int height) {
  Camera camera;
  camera.fov_y_rad = glm::radians(pose.fov_y_deg);
  camera.near = pose.near;
  camera.far = pose.far;
  camera.view = glm::lookAt(pose.eye, pose.target, pose.up);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const glm::vec2 jitter_ndc = 2.0f * pose.jitter_px / glm::vec2(width, height);
  camera.projection = glm::translate(glm::mat4(1.0f), glm::vec3(jitter_ndc, 0.0f)) *
                      glm::perspective(camera.fov_y_rad, aspect, pose.near, pose.far);
  return camera;
}

}  // namespace aolab
