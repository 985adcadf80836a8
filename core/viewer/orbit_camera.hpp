// The viewer's camera controller: orbit about a target, pan, dolly and fly, in the terms a
// pipeline config's camera is written in (eye, target, up, fov, depth range).
#pragma once

#include <glm/glm.hpp>

#include "scene/camera.hpp"

namespace aolab {

class OrbitCamera {
 public:
  explicit OrbitCamera(const CameraConfig& pose) { set_pose(pose); }

  void set_pose(const CameraConfig& pose);
  const CameraConfig& pose() const { return pose_; }

  // Mouse motion in pixels of a viewport `viewport_height` pixels high.
  void orbit(glm::vec2 delta_px);
  void pan(glm::vec2 delta_px, float viewport_height);
  void dolly(float wheel_steps);  // > 0 moves toward the target
  // Moves eye and target together: x right, y up, z forward, in metres.
  void fly(glm::vec3 move);
  // A speed that suits the scene's scale: a tenth of the distance to the target per second.
  float fly_speed() const { return 0.1f * glm::length(pose_.target - pose_.eye) + 0.5f; }

 private:
  glm::vec3 forward() const { return glm::normalize(pose_.target - pose_.eye); }
  glm::vec3 right() const { return glm::normalize(glm::cross(forward(), pose_.up)); }

  CameraConfig pose_;
};

}  // namespace aolab
