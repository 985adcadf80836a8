// Camera paths: a pose for each frame of an animation, computed, never stored per frame.
#pragma once

#include "scene/viewpoint.hpp"

#include <string>
#include <variant>
#include <vector>

namespace aolab {

// Circles `center` on a horizontal circle of `radius`, `height` above it, always looking at it.
// Angles are about +y, 0 placing the eye on +z of the centre; the sweep is spread over the frames
// so that a 360-degree orbit loops without repeating a frame.
struct OrbitPath {
  glm::vec3 center;
  float radius;
  float height;
  float start_deg;
  float sweep_deg;
  float fov_y_deg;
};

// Moves through `keys` (two or more) at an even pace: the first frame is the first key, the last
// frame the last, and the keys between are evenly spaced; eye, target and fov are interpolated
// linearly.
struct KeyframePath {
  std::vector<Pose> keys;
};

struct CameraPath {
  std::string name;
  int frames;  // at least 1
  std::variant<OrbitPath, KeyframePath> motion;

  // `frame` in [0, frames); throws std::out_of_range outside it.
  Pose at(int frame) const;
};

}  // namespace aolab
