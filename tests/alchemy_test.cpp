// Alchemy-specific behaviour; what every technique must do is in techniques_test.cpp.
#include "test_pipelines.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace aolab::test {
namespace {

std::string alchemy_pipeline(const std::string& scene, const std::string& camera,
                             const std::string& inputs = kGBufferInputs) {
  return ao_pipeline("alchemy", scene, camera, "{}", 96, 64, inputs);
}

const std::string kDepthOnly = "{depth: gbuffer.depth}";

// The AO image of one frame of `yaml`.
Image render_ao(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  auto run = make_run(yaml, overrides);
  run->render(1);
  return run->read("ao", "ao");
}

int differing_pixels(const Image& a, const Image& b) {
  int differing = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != b.pixels[i];
  return differing;
}

double mean_absolute_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
  return sum / static_cast<double>(a.pixels.size());
}

TEST(Alchemy, SetOverridesReachTheShader) {
  auto dark = make_run(alchemy_pipeline("box", kBoxView));
  auto none = make_run(alchemy_pipeline("box", kBoxView), {"ao.sigma=0"});
  dark->render(1);
  none->render(1);
  EXPECT_LT(channel_stats(dark->read("ao", "ao")).min, 0.5f);
  const Stats without = channel_stats(none->read("ao", "ao"));
  EXPECT_EQ(without.min, 1.0f);  // sigma = 0 scales the occlusion sum to nothing
}

TEST(Alchemy, TheSampleCountCompiledIntoTheProgramFollowsOverrides) {
  const Image a = render_ao(alchemy_pipeline("box", kBoxView));
  const Image b = render_ao(alchemy_pipeline("box", kBoxView), {"ao.samples=4"});
  EXPECT_GT(differing_pixels(a, b), static_cast<int>(a.pixels.size() / 10));
}

TEST(Alchemy, MoreRadiusDarkensTheCreaseNeighbourhood) {
  auto small = make_run(alchemy_pipeline("box", kBoxView), {"ao.radius=0.25"});
  auto large = make_run(alchemy_pipeline("box", kBoxView), {"ao.radius=1.5"});
  small->render(1);
  large->render(1);
  const glm::ivec2 near_box = project(*small, {0.0f, 0.0f, 0.9f});  // 0.4 m in front of the face
  EXPECT_GT(small->read("ao", "ao").at(near_box.x, near_box.y), 0.95f);
  EXPECT_LT(large->read("ao", "ao").at(near_box.x, near_box.y), 0.9f);
}

TEST(Alchemy, ThePyramidChangesFarTapsOnlySlightly) {
  const Image a = render_ao(alchemy_pipeline("box", kBoxView), {"ao.radius=1.5"});
  const Image b = render_ao(alchemy_pipeline("box", kBoxView), {"ao.radius=1.5", "ao.levels=4"});
  EXPECT_GT(differing_pixels(a, b), static_cast<int>(a.pixels.size() / 20));  // far taps did read coarse levels
  EXPECT_LT(mean_absolute_difference(a, b), 0.01);
  EXPECT_NEAR(channel_stats(b).mean, channel_stats(a).mean, 0.01);
}

TEST(Alchemy, NormalsFromDepthLeaveAPlaneUnoccluded) {
  for (const std::string& camera : {kTopDown, kOblique}) {
    // Unoccluded, as with the G-buffer's normal, to within a step of the r16f output below 1.
    EXPECT_GE(channel_stats(render_ao(alchemy_pipeline("plane", camera, kDepthOnly), {"ao.normal=depth"})).min, 0.999f)
        << camera;
  }
}

TEST(Alchemy, NormalsFromDepthGiveTheGBuffersAoInACorner) {
  auto gbuffer = make_run(alchemy_pipeline("corner", kCornerFront));
  auto depth = make_run(alchemy_pipeline("corner", kCornerFront, kDepthOnly), {"ao.normal=depth"});
  gbuffer->render(1);
  depth->render(1);
  const Image a = gbuffer->read("ao", "ao");
  const Image b = depth->read("ao", "ao");
  for (float distance : {0.1f, 0.3f, 0.6f}) {  // floor points in front of the wall
    const glm::ivec2 pixel = project(*gbuffer, {0.0f, 0.0f, distance});
    EXPECT_NEAR(b.at(pixel.x, pixel.y), a.at(pixel.x, pixel.y), 1e-3) << distance;
  }
  EXPECT_LT(channel_stats(a).min, 0.8f);  // the crease is dark
  EXPECT_LT(mean_absolute_difference(a, b), 5e-3);  // only quads across the crease see a bent normal
  for (const Renderer::Output& output : depth->renderer().outputs()) EXPECT_NE(output.slot, "normal") << output.pass;
}

// The declaration says so (the normal slot is required while normal is gbuffer), and the config
// validator refuses the pipeline before anything renders.
TEST(Alchemy, GBufferNormalsNeedTheNormalInput) {
  EXPECT_EQ(load_error(alchemy_pipeline("box", kBoxView, kDepthOnly)),
            "missing required input 'ao.inputs.normal' (rgba16f) of plugin 'alchemy', required by ao.normal = gbuffer");
}

}  // namespace
}  // namespace aolab::test
