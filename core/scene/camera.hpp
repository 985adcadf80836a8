// Perspective cameras: right-handed view space, looking down -Z.
#pragma once

#include <aolab/host.hpp>

#include <glm/vec2.hpp>

namespace aolab {

// Where a camera is and what it sees, as a pipeline config gives it.
struct CameraConfig {
  glm::vec3 eye{0, 0, 0};
  glm::vec3 target{0, 0, 0};
  glm::vec3 up{0, 1, 0};
  float fov_y_deg = 60.0f;
  float near = 0.1f;
  float far = 100.0f;
  // A shift of the image by a fraction of a pixel, (x right, y up), with no parallax: the
  // projection is offset, so every pass and the reference see the same shifted pixel centres.
  glm::vec2 jitter_px{0, 0};
};

Camera make_camera(const CameraConfig& pose, int width, int height);

}  // namespace aolab
