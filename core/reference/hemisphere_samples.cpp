#include "reference/hemisphere_samples.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

namespace aolab {

namespace {

float radical_inverse_base2(std::uint32_t bits) {
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return static_cast<float>(bits) * 0x1p-32f;
}

// A 32-bit integer mix (the "lowbias32" constants), good enough to decorrelate neighbours.
std::uint32_t mix(std::uint32_t value) {
  value ^= value >> 16;
  value *= 0x7feb352du;
  value ^= value >> 15;
  value *= 0x846ca68bu;
  value ^= value >> 16;
  return value;
}

float wrap(float value) { return value >= 1.0f ? value - 1.0f : value; }

}  // namespace

HemisphereSamples::HemisphereSamples(int count) {
  points_.reserve(count);
  for (int i = 0; i < count; ++i)
    points_.emplace_back((static_cast<float>(i) + 0.5f) / static_cast<float>(count),
                         radical_inverse_base2(static_cast<std::uint32_t>(i)));
}

glm::vec3 HemisphereSamples::direction(int index, glm::vec2 rotation) const {
  const glm::vec2 u{wrap(points_[index].x + rotation.x), wrap(points_[index].y + rotation.y)};
  const float radius = std::sqrt(u.x);
  const float angle = 2.0f * std::numbers::pi_v<float> * u.y;
  return {radius * std::cos(angle), radius * std::sin(angle), std::sqrt(std::max(0.0f, 1.0f - u.x))};
}

glm::vec2 pixel_rotation(int x, int y) {
  const std::uint32_t a = mix(static_cast<std::uint32_t>(x) * 0x9e3779b9u ^ mix(static_cast<std::uint32_t>(y)));
  const std::uint32_t b = mix(a ^ 0x85ebca6bu);
  return {static_cast<float>(a >> 8) * 0x1p-24f, static_cast<float>(b >> 8) * 0x1p-24f};
}

// Duff et al. 2017, "Building an Orthonormal Basis, Revisited".
glm::mat3 tangent_frame(glm::vec3 normal) {
  const float sign = std::copysign(1.0f, normal.z);
  const float a = -1.0f / (sign + normal.z);
  const float b = normal.x * normal.y * a;
  const glm::vec3 tangent{1.0f + sign * normal.x * normal.x * a, sign * b, -sign * normal.x};
  const glm::vec3 bitangent{b, sign + normal.y * normal.y * a, -normal.y};
  return {tangent, bitangent, normal};
}

}  // namespace aolab
