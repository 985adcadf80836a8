// Viewpoints and camera paths: the poses they give and the matrices those poses make.
#include "scene/builtin_scenes.hpp"
#include "scene/camera.hpp"
#include "scene/camera_path.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace aolab {
namespace {

void expect_near(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

const Viewpoint& view_of(const Scene& scene, const std::string& name) {
  for (const Viewpoint& view : scene.views)
    if (view.name == name) return view;
  throw std::out_of_range(name);
}

TEST(Viewpoint, CornerFrontViewMatrices) {
  // Eye (0, 1.5, 4) looking at (0, 0.5, 0): forward (0, -1, -4) / sqrt(17), right +x.
  const Scene corner = builtin_scene("corner");
  const Camera camera = make_camera(view_of(corner, "front").pose.camera(), 1600, 900);
  const float root17 = std::sqrt(17.0f);
  const glm::mat4& view = camera.view;  // column-major: view[column][row]
  expect_near({view[0][0], view[1][0], view[2][0]}, {1, 0, 0});
  expect_near({view[0][1], view[1][1], view[2][1]}, {0, 4 / root17, -1 / root17});
  expect_near({view[0][2], view[1][2], view[2][2]}, {0, 1 / root17, 4 / root17});
  expect_near({view[3][0], view[3][1], view[3][2]}, {0, -2 / root17, -17.5f / root17});
  expect_near(glm::vec3(view * glm::vec4(0, 0.5f, 0, 1)), {0, 0, -root17});  // the target, straight ahead

  const float focal = 1.0f / std::tan(glm::radians(25.0f));  // fov 50 degrees
  EXPECT_NEAR(camera.projection[1][1], focal, 1e-5f);
  EXPECT_NEAR(camera.projection[0][0], focal * 900.0f / 1600.0f, 1e-5f);
  EXPECT_NEAR(camera.projection[2][2], -(100.0f + 0.1f) / (100.0f - 0.1f), 1e-6f);
  EXPECT_NEAR(camera.projection[3][2], -2.0f * 100.0f * 0.1f / (100.0f - 0.1f), 1e-6f);
  EXPECT_EQ(camera.projection[2][3], -1.0f);
}

TEST(Camera, JitterShiftsTheImageWithoutParallax) {
  CameraConfig pose = view_of(builtin_scene("corner"), "front").pose.camera();
  const Camera still = make_camera(pose, 160, 90);
  pose.jitter_px = {0.25f, -0.5f};
  const Camera jittered = make_camera(pose, 160, 90);
  EXPECT_EQ(jittered.view, still.view);
  // Points near and far move by the same fraction of a pixel: (0.25, -0.5) px of a 160x90 image.
  for (const glm::vec4 point : {glm::vec4(0.3f, 0.8f, -2, 1), glm::vec4(-4, 2, -40, 1)}) {
    const glm::vec4 a = still.projection * point, b = jittered.projection * point;
    const glm::vec2 shift = (glm::vec2(b) / b.w - glm::vec2(a) / a.w) * 0.5f * glm::vec2(160, 90);
    EXPECT_NEAR(shift.x, 0.25f, 1e-4f);
    EXPECT_NEAR(shift.y, -0.5f, 1e-4f);
    EXPECT_NEAR(b.z / b.w, a.z / a.w, 1e-6f);  // depth is unchanged
  }
}

TEST(CameraPath, OrbitCirclesItsCentre) {
  // sphere_on_plane's orbit: centre (0, 0.5, 0), radius 5, 1.5 m above, 120 frames, from +z.
  const Scene scene = builtin_scene("sphere_on_plane");
  ASSERT_EQ(scene.paths.size(), 1u);
  const CameraPath& orbit = scene.paths[0];
  EXPECT_EQ(orbit.frames, 120);
  expect_near(orbit.at(0).eye, {0, 2, 5});
  expect_near(orbit.at(30).eye, {5, 2, 0});
  expect_near(orbit.at(60).eye, {0, 2, -5});
  expect_near(orbit.at(119).eye, {5 * std::sin(glm::radians(357.0f)), 2, 5 * std::cos(glm::radians(357.0f))});
  EXPECT_EQ(orbit.at(45).target, glm::vec3(0, 0.5f, 0));
  EXPECT_EQ(orbit.at(45).fov_y_deg, 50.0f);
  // Frame 30's camera on +x looks down -x at the centre, sqrt(5^2 + 1.5^2) away.
  const Camera camera = make_camera(orbit.at(30).camera(), 640, 360);
  expect_near(glm::vec3(camera.view * glm::vec4(0, 0.5f, 0, 1)), {0, 0, -std::sqrt(27.25f)}, 1e-4f);
  expect_near({camera.view[0][0], camera.view[1][0], camera.view[2][0]}, {0, 0, -1});  // right is -z
}

TEST(CameraPath, KeyframesAreEvenlySpacedAndInterpolatedLinearly) {
  const CameraPath path{"dolly", 5,
                        KeyframePath{{{{0, 1, 10}, {0, 0, 0}, 60}, {{0, 1, 6}, {0, 0, 0}, 40}, {{4, 1, 6}, {4, 0, 0}, 40}}}};
  EXPECT_EQ(path.at(0).eye, glm::vec3(0, 1, 10));
  EXPECT_EQ(path.at(1).eye, glm::vec3(0, 1, 8));  // halfway to the second key
  EXPECT_EQ(path.at(1).fov_y_deg, 50.0f);
  EXPECT_EQ(path.at(2).eye, glm::vec3(0, 1, 6));  // the second key
  EXPECT_EQ(path.at(3).target, glm::vec3(2, 0, 0));
  EXPECT_EQ(path.at(4).eye, glm::vec3(4, 1, 6));  // the last key
}

TEST(CameraPath, FramesOutsideThePathAreAnError) {
  const Scene forge = builtin_scene("forge");
  const CameraPath& orbit = forge.paths.front();
  try {
    orbit.at(120);
    FAIL() << "frame 120 of a 120-frame path";
  } catch (const std::out_of_range& error) {
    EXPECT_STREQ(error.what(), "camera path 'orbit' has frames 0 to 119, not 120");
  }
}

TEST(CameraPath, ForgeWalkInStartsAndEndsAtItsViews) {
  const Scene forge = builtin_scene("forge");
  const CameraPath& walk = forge.paths[1];
  EXPECT_EQ(walk.name, "walk_in");
  EXPECT_EQ(walk.at(0).eye, view_of(forge, "front").pose.eye);
  EXPECT_EQ(walk.at(walk.frames - 1).eye, view_of(forge, "anvil").pose.eye);
}

}  // namespace
}  // namespace aolab
