#include "viewer/orbit_camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace aolab {

namespace {

constexpr float kRadiansPerPixel = 0.005f;
constexpr float kMaxElevation = 1.55f;  // just short of the poles, where the up vector flips

}  // namespace

void OrbitCamera::set_pose(const CameraConfig& pose) { pose_ = pose; }

void OrbitCamera::orbit(glm::vec2 delta_px) {
  const glm::vec3 up = glm::normalize(pose_.up);
  const glm::vec3 offset = pose_.eye - pose_.target;
  const float elevation = std::asin(std::clamp(glm::dot(glm::normalize(offset), up), -1.0f, 1.0f));
  const float pitch = std::clamp(elevation + delta_px.y * kRadiansPerPixel, -kMaxElevation, kMaxElevation) - elevation;
  const glm::mat4 yaw_turn = glm::rotate(glm::mat4(1.0f), -delta_px.x * kRadiansPerPixel, up);
  const glm::mat4 pitch_turn = glm::rotate(glm::mat4(1.0f), -pitch, right());
  pose_.eye = pose_.target + glm::vec3(yaw_turn * pitch_turn * glm::vec4(offset, 0.0f));
}

void OrbitCamera::pan(glm::vec2 delta_px, float viewport_height) {
  const float distance = glm::length(pose_.target - pose_.eye);
  const float metres_per_pixel = 2.0f * distance * std::tan(glm::radians(pose_.fov_y_deg) * 0.5f) / viewport_height;
  const glm::vec3 camera_up = glm::cross(right(), forward());
  const glm::vec3 move = (-delta_px.x * right() + delta_px.y * camera_up) * metres_per_pixel;
  pose_.eye += move;
  pose_.target += move;
}

void OrbitCamera::dolly(float wheel_steps) {
  const glm::vec3 offset = pose_.eye - pose_.target;
  const float distance = std::max(glm::length(offset) * std::pow(0.9f, wheel_steps), 2.0f * pose_.near);
  pose_.eye = pose_.target + glm::normalize(offset) * distance;
}

void OrbitCamera::fly(glm::vec3 move) {
  const glm::vec3 world = move.x * right() + move.y * glm::normalize(pose_.up) + move.z * forward();
  pose_.eye += world;
  pose_.target += world;
}

}  // namespace aolab
