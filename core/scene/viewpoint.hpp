// Where a camera stands and what it looks at: a scene's named viewpoints and its paths' keys.
#pragma once

#include "scene/camera.hpp"

#include <glm/vec3.hpp>

#include <string>

namespace aolab {

struct Pose {
  glm::vec3 eye;
  glm::vec3 target;
  float fov_y_deg;

  // The camera this pose gives, with the default up vector and depth range.
  CameraConfig camera() const {
    CameraConfig config;
    config.eye = eye;
    config.target = target;
    config.fov_y_deg = fov_y_deg;
    return config;
  }
};

struct Viewpoint {
  std::string name;
  Pose pose;
};

}  // namespace aolab
