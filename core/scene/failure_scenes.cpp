// Scenes built to make screen-space AO fail in known ways: geometry thinner than the depth buffer
// can hold (thin, poles), large depth discontinuities (steps), and occluders outside the view (edge).
#include "scene/mesh_ops.hpp"
#include "scene/primitives.hpp"
#include "scene/test_scenes.hpp"

#include <glm/trigonometric.hpp>

#include <cmath>

namespace aolab {
namespace {

const glm::vec3 kWallAlbedo{0.7f, 0.72f, 0.75f};
const glm::vec3 kWoodAlbedo{0.6f, 0.45f, 0.3f};

// Five poles 5 cm across, then a fence of 21 slats 4 cm wide on two rails, before a wall.
std::vector<Mesh> thin_geometry() {
  Mesh poles{"poles", {}, {}, {}, {0.35f, 0.35f, 0.38f}};
  for (int i = -2; i <= 2; ++i) append(poles, make_cylinder(0.025f, 2.4f, 16), placement({i * 1.0f, 1.2f, -1}));
  Mesh fence{"fence", {}, {}, {}, kWoodAlbedo};
  for (int i = 0; i <= 20; ++i) append(fence, make_box({0.04f, 1.0f, 0.02f}), placement({-2 + 0.2f * i, 0.5f, 1}));
  for (float height : {0.25f, 0.8f}) append(fence, make_box({4.2f, 0.05f, 0.03f}), placement({0, height, 0.975f}));
  return {placed("floor", kTestFloorAlbedo, make_plane({40, 40})),
          placed("wall", kWallAlbedo, make_box({10, 3, 0.2f}), placement({0, 1.5f, -3.1f})), poles, fence};
}

// Nine poles 5 cm across, 0.4 m apart and 0.4 m in front of a wall: within an AO radius of 1 m of
// the wall, yet light passes between them and the wall.
std::vector<Mesh> poles_geometry() {
  Mesh poles{"poles", {}, {}, {}, {0.35f, 0.35f, 0.38f}};
  for (int i = -4; i <= 4; ++i) append(poles, make_cylinder(0.025f, 2.4f, 16), placement({i * 0.4f, 1.2f, 0.4f}));
  return {placed("floor", kTestFloorAlbedo, make_plane({40, 40})),
          placed("wall", kWallAlbedo, make_box({8, 3, 0.2f}), placement({0, 1.5f, -0.1f})), poles};
}

// Six steps up to a landing whose far edge drops 6 m to lower ground that runs to a far wall.
std::vector<Mesh> steps_geometry() {
  Mesh stairs{"stairs", {}, {}, {}, {0.65f, 0.6f, 0.55f}};
  for (int step = 0; step < 6; ++step) {
    const float height = 0.18f * static_cast<float>(step + 1);
    append(stairs, make_box({2, height, 0.3f}), placement({0, height * 0.5f, -0.15f - 0.3f * static_cast<float>(step)}));
  }
  append(stairs, make_box({6, 1.08f, 2}), placement({0, 0.54f, -2.8f}));  // the landing
  return {placed("ground", kTestFloorAlbedo, make_box({20, 6, 13.8f}), placement({0, -3, 3.1f})),
          placed("lower_ground", kTestFloorAlbedo, make_plane({40, 36.2f}), placement({0, -6, -21.9f})),
          placed("far_wall", kWallAlbedo, make_plane({40, 12}), placement({0, 0, -40}, {90, 0, 0})), stairs};
}

// The edge scene's view, looking level down -z; its frustum places the occluder.
const Viewpoint kEdgeView{"main", {{0, 1, 5}, {0, 1, 0}, 50}};
constexpr float kEdgeAspect = 16.0f / 9.0f;

// A 2 m tall box whose right face is 5 cm outside the left edge of kEdgeView at a 16:9 aspect,
// 5 m in front of the eye, so it darkens visible floor that no screen-space method can see it from.
std::vector<Mesh> edge_geometry() {
  const float far_corner_distance = kEdgeView.pose.eye.z + 0.25f;
  const float tan_half_width = std::tan(glm::radians(kEdgeView.pose.fov_y_deg) * 0.5f) * kEdgeAspect;
  const float right_face = -far_corner_distance * tan_half_width - 0.05f;
  return {placed("floor", kTestFloorAlbedo, make_plane({40, 40})),
          placed("occluder", kWallAlbedo, make_box({0.5f, 2, 0.5f}), placement({right_face - 0.25f, 1, 0}))};
}

}  // namespace

SceneDefinition thin_scene() {
  return {"thin",
          "poles and a fence of thin slats in front of a wall",
          {{"front", {{0, 1.2f, 5}, {0, 1, -3}, 50}}, {"close", {{0.8f, 0.9f, 2.4f}, {0, 0.7f, -1}, 50}}},
          {},
          thin_geometry};
}

SceneDefinition poles_scene() {
  return {"poles",
          "thin poles 0.4 m in front of a wall",
          {{"front", {{0, 1.2f, 4}, {0, 1.1f, 0}, 50}}, {"close", {{0.7f, 1.0f, 2.2f}, {0, 1.0f, 0}, 50}}},
          {},
          poles_geometry};
}

SceneDefinition steps_scene() {
  return {"steps",
          "stairs up to a landing that drops 6 m to lower ground",
          {{"front", {{0, 2.2f, 4}, {0, 0.6f, -4}, 50}}, {"side", {{4, 2, 1}, {0, 0.6f, -2}, 50}}},
          {},
          steps_geometry};
}

SceneDefinition edge_scene() {
  return {"edge",
          "an occluder just outside the left edge of the main view (16:9)",
          {kEdgeView, {"reveal", {{0, 1.5f, 8}, {-2, 0.8f, 0}, 60}}},
          {},
          edge_geometry};
}

}  // namespace aolab
