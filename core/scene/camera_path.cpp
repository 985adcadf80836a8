#include "scene/camera_path.hpp"

#include <glm/common.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aolab {
namespace {

Pose orbit_pose(const OrbitPath& orbit, int frame, int frames) {
  const float angle = glm::radians(orbit.start_deg + orbit.sweep_deg * static_cast<float>(frame) / static_cast<float>(frames));
  const glm::vec3 offset(orbit.radius * std::sin(angle), orbit.height, orbit.radius * std::cos(angle));
  return {orbit.center + offset, orbit.center, orbit.fov_y_deg};
}

Pose keyframe_pose(const KeyframePath& path, int frame, int frames) {
  if (frames == 1) return path.keys.front();
  const float t = static_cast<float>(frame) * static_cast<float>(path.keys.size() - 1) / static_cast<float>(frames - 1);
  const std::size_t key = std::min(static_cast<std::size_t>(t), path.keys.size() - 2);
  const float s = t - static_cast<float>(key);
  const Pose& from = path.keys[key];
  const Pose& to = path.keys[key + 1];
  return {glm::mix(from.eye, to.eye, s), glm::mix(from.target, to.target, s), glm::mix(from.fov_y_deg, to.fov_y_deg, s)};
}

}  // namespace

Pose CameraPath::at(int frame) const {
  if (frame < 0 || frame >= frames)
    throw std::out_of_range("camera path '" + name + "' has frames 0 to " + std::to_string(frames - 1) +
                            ", not " + std::to_string(frame));
  if (const auto* orbit = std::get_if<OrbitPath>(&motion)) return orbit_pose(*orbit, frame, frames);
  return keyframe_pose(std::get<KeyframePath>(motion), frame, frames);
}

}  // namespace aolab
