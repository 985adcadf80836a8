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
  camera.projection = glm::perspective(camera.fov_y_rad, aspect, pose.near, pose.far);
  return camera;
}

}  // namespace aolab
