// The creature: a pangolin-like animal standing low on the ground, its back and tail armoured with
// overlapping plates, each plate ridged with scutes, on four legs with clawed paws. Occlusion
// all over: under every plate edge, between the scutes, where legs meet body and body meets ground.
#include "scene/mesh_ops.hpp"
#include "scene/primitives.hpp"
#include "scene/study_scenes.hpp"
#include "scene/swept_surface.hpp"

#include <glm/common.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <span>

namespace aolab {
namespace {

constexpr int kBodyRings = 120, kBodySegments = 48;
constexpr int kLegRings = 24, kLegSegments = 20;
constexpr int kPlates = 16;
constexpr float kArmourStart = 0.06f, kArmourEnd = 0.78f;  // along the body, tail tip = 0

// Catmull-Rom through (s, value) keys evenly spread over [0, 1].
float smooth_keys(std::span<const float> keys, float s) {
  const float t = glm::clamp(s, 0.0f, 1.0f) * static_cast<float>(keys.size() - 1);
  const int k = std::min(static_cast<int>(t), static_cast<int>(keys.size()) - 2);
  const float u = t - static_cast<float>(k);
  auto key = [&](int i) { return keys[static_cast<std::size_t>(glm::clamp(i, 0, static_cast<int>(keys.size()) - 1))]; };
  const float p0 = key(k - 1), p1 = key(k), p2 = key(k + 1), p3 = key(k + 2);
  return 0.5f * (2 * p1 + (p2 - p0) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u + (3 * p1 - p0 - 3 * p2 + p3) * u * u * u);
}

// Body radius from the tail tip (s = 0) to the snout (s = 1).
float body_radius(float s) {
  static constexpr float kRadii[] = {0.0f,  0.06f, 0.12f, 0.19f, 0.27f, 0.36f, 0.44f, 0.5f, 0.52f, 0.5f, 0.45f,
                                     0.38f, 0.3f,  0.24f, 0.22f, 0.24f, 0.25f, 0.23f, 0.19f, 0.12f, 0.0f};
  return std::max(0.0f, smooth_keys(kRadii, s));
}

glm::vec3 body_spine(float s) {
  const float lift = 0.25f * glm::smoothstep(0.7f, 0.95f, s);
  return {-1.8f + 3.6f * s, 0.12f + 0.85f * body_radius(s) + lift, 0.22f * std::sin(glm::pi<float>() * (1.4f * s - 0.2f))};
}

// How far the armour stands out at (s, angle from the top), in units of the body radius: plates
// thickest at their tail end, overlapping the next one tailwards; scutes ridging each plate,
// offset from plate to plate. The back and flanks are armoured, the belly is not.
float armour(float s, float angle) {
  if (s < kArmourStart || s > kArmourEnd) return 0.0f;
  const float t = (s - kArmourStart) / (kArmourEnd - kArmourStart) * kPlates;
  const float plate = 1.0f - (t - std::floor(t));
  const float offset = static_cast<int>(t) % 2 ? glm::half_pi<float>() : 0.0f;
  const float scute = std::pow(std::abs(std::cos(9.0f * angle + offset)), 3.0f);
  const float back = glm::smoothstep(-0.6f, 0.1f, std::cos(angle));
  const float fade = glm::smoothstep(kArmourStart, kArmourStart + 0.08f, s) * glm::smoothstep(kArmourEnd, kArmourEnd - 0.04f, s);
  return back * fade * (0.22f * plate + 0.07f * scute);
}

std::vector<SpineFrame> body_frames() {
  std::vector<glm::vec3> spine;
  for (int ring = 0; ring <= kBodyRings; ++ring) spine.push_back(body_spine(static_cast<float>(ring) / kBodyRings));
  return spine_frames(spine, {0, 1, 0});
}

Mesh make_body(const std::vector<SpineFrame>& frames) {
  auto position = [&frames](int ring, int segment) {
    const float s = static_cast<float>(ring) / kBodyRings;
    const float angle = glm::two_pi<float>() * static_cast<float>(segment) / kBodySegments;
    const float radius = body_radius(s) * (1.0f + armour(s, angle));
    const float up = std::cos(angle) * (std::cos(angle) < 0.0f ? 0.75f : 1.0f);  // a flatter belly
    const SpineFrame& frame = frames[static_cast<std::size_t>(ring)];
    return frame.point + radius * (up * frame.normal + 1.05f * std::sin(angle) * frame.binormal);
  };
  return make_swept_surface({kBodyRings, kBodySegments, position, true, true});
}

// A leg from inside the body at `hip`, bending towards `knee` (a Bezier control point), down to
// a rounded paw whose lowest point is `paw`.
Mesh make_leg(glm::vec3 hip, glm::vec3 knee, glm::vec3 paw) {
  std::vector<glm::vec3> spine;
  for (int ring = 0; ring <= kLegRings; ++ring) {
    const float u = static_cast<float>(ring) / kLegRings;
    spine.push_back((1 - u) * (1 - u) * hip + 2 * u * (1 - u) * knee + u * u * paw);
  }
  const std::vector<SpineFrame> frames = spine_frames(spine, {1, 0, 0});
  auto position = [frames](int ring, int segment) {
    const float u = static_cast<float>(ring) / kLegRings;
    const float end = u > 0.85f ? std::sqrt(std::max(0.0f, 1.0f - std::pow((u - 0.85f) / 0.15f, 2.0f))) : 1.0f;
    const float radius = glm::mix(0.15f, 0.09f, u) * end;
    const float angle = glm::two_pi<float>() * static_cast<float>(segment) / kLegSegments;
    const SpineFrame& frame = frames[static_cast<std::size_t>(ring)];
    return frame.point + radius * (std::cos(angle) * frame.normal + std::sin(angle) * frame.binormal);
  };
  return make_swept_surface({kLegRings, kLegSegments, position, false, true});
}

// Four legs from the body's flanks at the hips and shoulders, each paw with three claws.
void add_legs(const std::vector<SpineFrame>& frames, Mesh& body, Mesh& claws) {
  for (float s : {0.36f, 0.62f})
    for (float side : {-1.0f, 1.0f}) {
      const SpineFrame& at = frames[static_cast<std::size_t>(s * kBodyRings)];
      const float r = body_radius(s);
      const glm::vec3 out = side * at.binormal;
      const glm::vec3 hip = at.point + 0.55f * r * out - 0.2f * r * at.normal;
      const glm::vec3 outwards = 0.45f * glm::normalize(glm::vec3(out.x, 0, out.z));
      const glm::vec3 paw = glm::vec3(hip.x + 0.12f, 0, hip.z) + outwards;
      const glm::vec3 knee = hip + 0.6f * outwards - glm::vec3(0, 0.05f, 0);
      append(body, make_leg(hip, knee, paw));
      for (float spread : {-0.05f, 0.0f, 0.05f})
        append(claws, make_cone(0.018f, 0.09f, 8), placement({paw.x + 0.07f, 0.05f, paw.z + spread}, {0, 0, -105}));
    }
}

std::vector<Mesh> creature_geometry() {
  const std::vector<SpineFrame> frames = body_frames();
  Mesh body = placed("body", {0.55f, 0.45f, 0.33f}, make_body(frames));
  Mesh claws{"claws", {}, {}, {}, {0.2f, 0.18f, 0.16f}};
  add_legs(frames, body, claws);
  Mesh eyes{"eyes", {}, {}, {}, {0.05f, 0.05f, 0.05f}};
  const SpineFrame& head = frames[static_cast<std::size_t>(0.9f * kBodyRings)];
  const float head_radius = body_radius(0.9f);
  for (float side : {-1.0f, 1.0f})
    append(eyes, make_sphere(0.035f, 8),
           placement(head.point + head_radius * (0.85f * side * head.binormal + 0.4f * head.normal)));
  return {placed("ground", {0.55f, 0.52f, 0.45f}, make_plane({16, 16})), std::move(body), std::move(claws), std::move(eyes)};
}

const Pose kThreeQuarter{{2.6f, 1.5f, 3.2f}, {0, 0.45f, 0}, 45};
const Pose kBack{{-1.2f, 2.4f, -2.4f}, {0.1f, 0.5f, 0}, 45};

}  // namespace

SceneDefinition creature_scene() {
  return {"creature",
          "an armoured animal: overlapping plates and scutes all over its back, legs, claws",
          {{"three_quarter", kThreeQuarter}, {"back", kBack}},
          {{"orbit", 120, OrbitPath{{0, 0.45f, 0}, 4.2f, 1.4f, 0, 360, 45}}},
          creature_geometry};
}

}  // namespace aolab
