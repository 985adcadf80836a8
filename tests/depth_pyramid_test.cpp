// The depth pyramid (aolab/depth_pyramid.hpp), one scheme for every technique that reads one: the
// same parameter everywhere; at 1 level no pyramid is built; with more, far taps read coarse levels
// at the full-resolution texel their depth came from, which moves where they read, not what they
// measure.
#include "test_support.hpp"

#include "check/conformance.hpp"

#include <aolab/depth_pyramid.hpp>

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

namespace aolab::test {
namespace {

struct Technique {
  std::string plugin;
  std::string params;
  std::string inputs;
  // Its coarse taps are placed at the full-resolution texel their depth came from; SAO keeps the
  // paper's, the texel it aimed at.
  bool placed_at_source = true;
};

std::ostream& operator<<(std::ostream& out, const Technique& technique) { return out << technique.plugin; }

const std::string kGeometry = "{depth: gbuffer.depth, normal: gbuffer.normal}";

const Technique kTechniques[] = {
    {"alchemy", "{radius: 1}", kGeometry},
    {"sao", "{radius: 1}", "{depth: gbuffer.depth}", false},
    {"gtao", "{radius: 1, slices: 2}", kGeometry},
    {"vbao", "{radius: 1, slices: 2}", kGeometry},
    {"ue4", "{radius: 1, samples: 16, steps: 4}", kGeometry},
    {"hbao", "{radius: 1, angle_bias: 0}", kGeometry},
    {"ssao", "{radius: 1}", kGeometry},
};

// The reference's views of the analytic scenes (tests/reference_test.cpp).
const std::string kCornerView = "{eye: [0, 2.2, 2.6], target: [0, 0, 0.9], fov_y_deg: 60}";
const std::string kOblique = "{eye: [0, 3, 8], target: [0, 0, 2], fov_y_deg: 60}";
const std::string kContactView = "{eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50}";  // configs/*.yaml

// At 96x72 these views put the 1 m radius 15 to 31 pixels from the pixel, so that the taps 16 px
// or farther read level 1, as taps of that radius do at 3840x2160 on the default view.
const std::string kCoarse = "ao.levels=4";
const std::string kFullResolution = "ao.levels=1";

std::unique_ptr<PipelineRun> render(const Technique& technique, const std::string& scene, const std::string& camera,
                                    const std::vector<std::string>& overrides = {}) {
  auto run = make_run("output: {width: 96, height: 72}\nscene: " + scene + "\ncamera: " + camera +
                          "\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n"
                          "  - {name: ao, plugin: " + technique.plugin + ", params: " + technique.params +
                          ", inputs: " + technique.inputs + "}\n",
                      overrides);
  run->render(1);
  return run;
}

Image render_ao(const Technique& technique, const std::string& scene, const std::string& camera,
                const std::vector<std::string>& overrides = {}) {
  return render(technique, scene, camera, overrides)->read("ao", "ao");
}

class DepthPyramidTechnique : public ::testing::TestWithParam<Technique> {};

TEST_P(DepthPyramidTechnique, DeclaresTheOneParameter) {
  const PluginDescriptor* plugin = plugins().find(GetParam().plugin);
  ASSERT_NE(plugin, nullptr);
  const ParamInfo& levels = plugin->params[ParamValues::defaults(*plugin).index_of("levels")];
  const ParamInfo expected = DepthPyramid::param(static_cast<int>(levels.default_value));
  EXPECT_EQ(std::string_view(levels.doc), expected.doc);
  EXPECT_EQ(levels.type, expected.type);
  EXPECT_EQ(levels.max, expected.max);
  EXPECT_EQ(levels.role, ParamRole::Cost);
  EXPECT_FALSE(levels.tunable);
}

TEST_P(DepthPyramidTechnique, BuildsNoneAtOneLevel) {
  auto full = render(GetParam(), "corner", kCornerView, {kFullResolution});
  auto coarse = render(GetParam(), "corner", kCornerView, {kCoarse});
  EXPECT_TRUE(full->renderer().timings().passes[1].sections_ms.empty());
  for (const char* section : {"pyramid", "taps"})
    EXPECT_EQ(coarse->renderer().timings().passes[1].sections_ms.count(section), 1u) << section;
}

TEST_P(DepthPyramidTechnique, LeavesAPlaneUnoccluded) {
  // A coarse tap placed at the full-resolution texel its depth came from lies on the plane; one at
  // the texel it aimed at (SAO's) lies up to a texel of its level off it.
  const Image full = render_ao(GetParam(), "plane", kOblique, {kFullResolution});
  const Image coarse = render_ao(GetParam(), "plane", kOblique, {kCoarse});
  if (GetParam().placed_at_source) {
    EXPECT_GE(channel_stats(coarse).min, channel_stats(full).min - 1e-3f);
  }
  EXPECT_GE(channel_stats(coarse).min, 0.98f);
}

TEST_P(DepthPyramidTechnique, KeepsTheCornerProfile) {
  // Floor points 0.1 to 0.9 m from the corner's wall, within 0.04 of their full-resolution AO
  // (5x5 means: single pixels carry the per-pixel rotation's noise). A coarse tap sits up to a
  // texel of its level from where it was aimed. With each level's size from llvmpipe's
  // textureSize at the tap's level, UE4's crease at 0.1 m darkened by 0.052.
  auto corner = render(GetParam(), "corner", kCornerView, {kFullResolution});
  const Image full = corner->read("ao", "ao");
  const Image coarse = render_ao(GetParam(), "corner", kCornerView, {kCoarse});
  for (float distance : {0.1f, 0.3f, 0.6f, 0.9f}) {
    const glm::ivec2 pixel = project(*corner, {0.0f, 0.0f, distance});
    EXPECT_NEAR(window_mean(coarse, pixel), window_mean(full, pixel), 0.04f) << distance << " m from the wall";
  }
}

TEST_P(DepthPyramidTechnique, ReadsFarTapsFromCoarseLevels) {
  // The default scene's objects are no planes: there a coarse level changes what a far tap sees
  // (on planes SSAO's tangent-plane depth is the same from any texel of the plane).
  const Image full = render_ao(GetParam(), "default", kContactView, {kFullResolution, "ao.radius=3"});
  const Image coarse = render_ao(GetParam(), "default", kContactView, {kCoarse, "ao.radius=3"});
  EXPECT_NE(full.pixels, coarse.pixels);
}

INSTANTIATE_TEST_SUITE_P(Techniques, DepthPyramidTechnique, ::testing::ValuesIn(kTechniques),
                         [](const auto& info) { return info.param.plugin; });

// The coarse levels are rounded down in size: a far tap in the last rows of an image whose height
// is no multiple of 2^level must read the level's last texel, not outside it (a zero depth there
// is a point at the eye, a false occluder of everything within the radius).
TEST(DepthPyramid, FarTapsInTheLastRowsFindNoFalseOccluder) {
  // 36 rows: levels 3 and 4 have 4 and 2 rows, which cover 32 of them.
  auto run = make_run(R"(output: {width: 64, height: 36}
scene: plane
camera: {eye: [0, 3, 3], target: [0, 0, 0], fov_y_deg: 50}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - {name: ao, plugin: sao, params: {radius: 10}, inputs: {depth: gbuffer.depth}}
)");
  run->render(1);
  // An open plane; SAO's own far taps (clamped at the edge, read from coarse levels) leave it at
  // 0.95 on average, the reads outside the levels took it to 0.84.
  EXPECT_GT(channel_stats(run->read("ao", "ao")).mean, 0.93);
}

}  // namespace
}  // namespace aolab::test
