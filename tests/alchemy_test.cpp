// Alchemy AO on the smallest scenes that show each property.
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace aolab::test {
namespace {

std::string ao_pipeline(const std::string& scene, const std::string& camera) {
  return "output: {width: 96, height: 64}\n"
         "scene: " + scene + "\n"
         "camera: " + camera + "\n"
         "passes:\n"
         "  - {name: gbuffer, plugin: gbuffer}\n"
         "  - {name: ao, plugin: alchemy, inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}\n";
}

const std::string kTopDown = "{eye: [0, 6, 0], target: [0, 0, 0], up: [0, 0, -1], fov_y_deg: 60}";
const std::string kOblique = "{eye: [0, 3, 8], target: [0, 0, 2], fov_y_deg: 60}";
const std::string kBoxView = "{eye: [0, 2.5, 4], target: [0, 0.3, 0], fov_y_deg: 50}";

TEST(Alchemy, FlatPlaneFacingTheCameraIsUnoccluded) {
  auto run = make_run(ao_pipeline("plane", kTopDown));
  run->render(1);
  const Stats ao = channel_stats(run->read("ao", "ao"));
  EXPECT_GE(ao.min, 0.98f);
  EXPECT_LE(ao.max, 1.0f);
}

TEST(Alchemy, ObliqueFloorHasNoSelfOcclusion) {
  auto run = make_run(ao_pipeline("plane", kOblique));
  run->render(1);
  EXPECT_GE(channel_stats(run->read("ao", "ao")).min, 0.98f);
}

TEST(Alchemy, BoxOnTheFloorDarkensTheContactCrease) {
  auto run = make_run(ao_pipeline("box", kBoxView));
  run->render(1);
  const Image ao = run->read("ao", "ao");
  // The unit box sits on [-0.5, 0.5]^2; its front face is at z = 0.5.
  const glm::ivec2 crease = project(*run, {0.0f, 0.02f, 0.53f});
  const glm::ivec2 open_floor = project(*run, {0.0f, 0.0f, 2.2f});
  EXPECT_LT(ao.at(crease.x, crease.y), 0.8f);
  EXPECT_GT(ao.at(open_floor.x, open_floor.y), 0.95f);
}

TEST(Alchemy, StaysInUnitRangeWithSky) {
  auto run = make_run(ao_pipeline("default", "{eye: [5.5, 1.5, 6.5], target: [0, 1.5, 0], fov_y_deg: 60}"));
  run->render(1);
  const Image ao = run->read("ao", "ao");
  const Stats stats = channel_stats(ao);
  EXPECT_GE(stats.min, 0.0f);
  EXPECT_LE(stats.max, 1.0f);
  EXPECT_EQ(ao.at(ao.width / 2, ao.height - 1), 1.0f);  // sky at the top
  for (float value : ao.pixels) ASSERT_FALSE(std::isnan(value));
}

TEST(Alchemy, SetOverridesReachTheShader) {
  auto dark = make_run(ao_pipeline("box", kBoxView));
  auto none = make_run(ao_pipeline("box", kBoxView), {"ao.sigma=0"});
  dark->render(1);
  none->render(1);
  EXPECT_LT(channel_stats(dark->read("ao", "ao")).min, 0.5f);
  const Stats without = channel_stats(none->read("ao", "ao"));
  EXPECT_EQ(without.min, 1.0f);  // sigma = 0 scales the occlusion sum to nothing
}

TEST(Alchemy, MoreRadiusDarkensTheCreaseNeighbourhood) {
  auto small = make_run(ao_pipeline("box", kBoxView), {"ao.radius=0.25"});
  auto large = make_run(ao_pipeline("box", kBoxView), {"ao.radius=1.5"});
  small->render(1);
  large->render(1);
  const glm::ivec2 near_box = project(*small, {0.0f, 0.0f, 0.9f});  // 0.4 m in front of the face
  EXPECT_GT(small->read("ao", "ao").at(near_box.x, near_box.y), 0.95f);
  EXPECT_LT(large->read("ao", "ao").at(near_box.x, near_box.y), 0.9f);
}

}  // namespace
}  // namespace aolab::test
