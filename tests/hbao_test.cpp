// HBAO on the smallest scenes that show its attenuation, its angle bias and its flat-surface exactness.
#include "test_pipelines.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace aolab::test {
namespace {

std::string hbao_pipeline(const std::string& scene, const std::string& camera) {
  return ao_pipeline("hbao", scene, camera, "{radius: 1, directions: 8, steps: 8}");
}

// Mean over a 5x5 window about the pixel showing `world` (single pixels carry the rotation's noise).
float window_mean(const PipelineRun& run, const Image& ao, glm::vec3 world) {
  const glm::ivec2 centre = project(run, world);
  float sum = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) sum += ao.at(centre.x + dx, centre.y + dy);
  return sum / 25.0f;
}

// Visibility of the corner's floor at these distances from the wall.
std::vector<float> corner_profile(const std::vector<std::string>& overrides, const std::vector<float>& distances) {
  auto run = make_run(hbao_pipeline("corner", kCornerView), overrides);
  run->render(1);
  const Image ao = run->read("ao", "ao");
  std::vector<float> profile;
  for (float d : distances) profile.push_back(window_mean(*run, ao, {0.0f, 0.0f, d}));
  return profile;
}

TEST(Hbao, OcclusionFallsWithDistanceToTheWallAndStopsAtTheRadius) {
  const std::vector<float> profile = corner_profile({}, {0.1f, 0.3f, 0.6f, 1.3f});
  EXPECT_LT(profile[0], 0.75f);
  EXPECT_LT(profile[0] + 0.05f, profile[1]);
  EXPECT_LT(profile[1] + 0.05f, profile[2]);
  EXPECT_EQ(profile[3], 1.0f);  // the wall is farther than the 1 m radius
}

TEST(Hbao, AngleBiasLightensTheCrease) {
  float previous = 0.0f;
  for (const char* bias : {"0", "15", "30", "45"}) {
    const float crease = corner_profile({std::string("ao.angle_bias=") + bias}, {0.1f})[0];
    EXPECT_GT(crease, previous + 0.01f) << "bias " << bias;
    previous = crease;
  }
}

TEST(Hbao, ObliqueFloorIsExactlyUnoccludedWithoutBias) {
  // Taps on the tangent plane are corrected to the tangent's elevation, so no bias is needed.
  for (const char* radius : {"0.05", "0.5", "2"}) {
    auto run = make_run(hbao_pipeline("plane", kOblique), {std::string("ao.radius=") + radius, "ao.angle_bias=0"});
    run->render(1);
    EXPECT_GE(channel_stats(run->read("ao", "ao")).min, 0.99f) << "radius " << radius;
  }
}

}  // namespace
}  // namespace aolab::test
