// One depth pyramid level per pixel (`level_reach`) in the techniques whose taps span a world-space
// radius: it moves where a far-reaching pixel reads its taps, not what the taps measure.
#include "test_pipelines.hpp"
#include "test_support.hpp"

#include "check/conformance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace aolab::test {
namespace {

struct Technique {
  std::string plugin;
  std::string params;
};

std::ostream& operator<<(std::ostream& out, const Technique& technique) { return out << technique.plugin; }

const Technique kTechniques[] = {
    {"ue4", "{radius: 1, samples: 16, steps: 4}"},
    {"hbao", "{radius: 1, angle_bias: 0}"},
    {"ssao", "{radius: 1}"},
};

// At 96x72 these views put the 1 m radius 15 to 31 pixels from the pixel: a reach of 16 pixels
// sends nearly every pixel to level 1, as a reach of 300 does at 3840x2160 on the default view.
const std::string kCoarse = "ao.level_reach=16";

std::unique_ptr<PipelineRun> render(const Technique& technique, const std::string& scene, const std::string& camera,
                                    const std::vector<std::string>& overrides = {}) {
  auto run = make_run(ao_pipeline(technique.plugin, scene, camera, technique.params), overrides);
  run->render(1);
  return run;
}

Image render_ao(const Technique& technique, const std::string& scene, const std::string& camera,
                const std::vector<std::string>& overrides = {}) {
  return render(technique, scene, camera, overrides)->read("ao", "ao");
}

class PixelLevel : public ::testing::TestWithParam<Technique> {};

TEST_P(PixelLevel, LeavesAPlaneUnoccluded) {
  // A coarse tap is placed at the full-resolution texel its depth came from, so it lies on the plane.
  const Image full = render_ao(GetParam(), "plane", kOblique);
  const Image coarse = render_ao(GetParam(), "plane", kOblique, {kCoarse});
  EXPECT_GE(channel_stats(coarse).min, channel_stats(full).min - 1e-3f);
  EXPECT_GE(channel_stats(coarse).min, 0.98f);
}

TEST_P(PixelLevel, KeepsTheCornerProfile) {
  // Floor points 0.1 to 0.9 m from the corner's wall, within 0.04 of their full-resolution AO
  // (5x5 means: single pixels carry the per-pixel rotation's noise). A coarse tap sits up to a
  // texel from where it was aimed: nearest the wall, where the first steps land on it or not,
  // HBAO's crease darkens by 0.035.
  auto corner = render(GetParam(), "corner", kCornerView);
  const Image full = corner->read("ao", "ao");
  const Image coarse = render_ao(GetParam(), "corner", kCornerView, {kCoarse});
  EXPECT_NE(full.pixels, coarse.pixels);  // the far taps did read coarse levels
  for (float distance : {0.1f, 0.3f, 0.6f, 0.9f}) {
    const glm::ivec2 pixel = project(*corner, {0.0f, 0.0f, distance});
    EXPECT_NEAR(window_mean(coarse, pixel), window_mean(full, pixel), 0.04f) << distance << " m from the wall";
  }
}

TEST_P(PixelLevel, IsOffByDefault) {
  EXPECT_EQ(render_ao(GetParam(), "corner", kCornerView).pixels,
            render_ao(GetParam(), "corner", kCornerView, {"ao.level_reach=0"}).pixels);
}

INSTANTIATE_TEST_SUITE_P(Techniques, PixelLevel, ::testing::ValuesIn(kTechniques),
                         [](const auto& info) { return info.param.plugin; });

}  // namespace
}  // namespace aolab::test
