// Alchemy-specific behaviour; what every technique must do is in techniques_test.cpp.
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

const std::string kBoxView = "{eye: [0, 2.5, 4], target: [0, 0.3, 0], fov_y_deg: 50}";

TEST(Alchemy, SetOverridesReachTheShader) {
  auto dark = make_run(ao_pipeline("box", kBoxView));
  auto none = make_run(ao_pipeline("box", kBoxView), {"ao.sigma=0"});
  dark->render(1);
  none->render(1);
  EXPECT_LT(channel_stats(dark->read("ao", "ao")).min, 0.5f);
  const Stats without = channel_stats(none->read("ao", "ao"));
  EXPECT_EQ(without.min, 1.0f);  // sigma = 0 scales the occlusion sum to nothing
}

TEST(Alchemy, TheSampleCountCompiledIntoTheProgramFollowsOverrides) {
  auto sixteen = make_run(ao_pipeline("box", kBoxView));
  auto four = make_run(ao_pipeline("box", kBoxView), {"ao.samples=4"});
  sixteen->render(1);
  four->render(1);
  const Image a = sixteen->read("ao", "ao");
  const Image b = four->read("ao", "ao");
  int differing = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != b.pixels[i];
  EXPECT_GT(differing, static_cast<int>(a.pixels.size() / 10));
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

TEST(Alchemy, ThePyramidChangesFarTapsOnlySlightly) {
  auto full = make_run(ao_pipeline("box", kBoxView), {"ao.radius=1.5"});
  auto pyramid = make_run(ao_pipeline("box", kBoxView), {"ao.radius=1.5", "ao.levels=4"});
  full->render(1);
  pyramid->render(1);
  const Image a = full->read("ao", "ao");
  const Image b = pyramid->read("ao", "ao");
  double difference = 0;
  int differing = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    difference += std::abs(a.pixels[i] - b.pixels[i]);
    differing += a.pixels[i] != b.pixels[i];
  }
  EXPECT_GT(differing, static_cast<int>(a.pixels.size() / 20));  // far taps did read coarse levels
  EXPECT_LT(difference / a.pixels.size(), 0.01);
  EXPECT_NEAR(channel_stats(b).mean, channel_stats(a).mean, 0.01);
}

}  // namespace
}  // namespace aolab::test
