// The G-buffer's second depth layer: the nearest surface more than min_separation behind the
// first, peeled in a second geometry pass, allocated and drawn only when some pass reads it.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace aolab::test {
namespace {

// A wall at z = 0 and a 1 m square 0.5 m in front of it, seen head-on from 4 m: every wall pixel
// is at view depth 4 exactly, the square's at 3.5.
std::string plates_pipeline(const std::string& gbuffer_params, const std::string& rest = "") {
  const std::string scene = write_file(temp_dir() / "plates.yaml",
                                       "instances:\n"
                                       "  - {name: wall, shape: plane, size: [8, 8], rotate_deg: [90, 0, 0]}\n"
                                       "  - {name: square, shape: plane, size: [1, 1], rotate_deg: [90, 0, 0], "
                                       "translate: [0, 0, 0.5]}\n")
                                .string();
  return "output: {width: 64, height: 48}\nscene: " + scene +
         "\ncamera: {eye: [0, 0, 4], target: [0, 0, 0], fov_y_deg: 40}\n"
         "passes:\n  - {name: gbuffer, plugin: gbuffer, params: " + gbuffer_params + "}\n" + rest;
}

std::vector<std::string> output_names(const PipelineRun& run) {
  std::vector<std::string> names;
  for (const Renderer::Output& output : run.renderer().outputs()) names.push_back(output.pass + "." + output.slot);
  return names;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(SecondLayer, IsTheBackPlaneWhereTheSquareCoversItAndFarElsewhere) {
  auto run = make_run(plates_pipeline("{min_separation: 0.2}"));
  run->render(1);
  const Image depth = run->read("gbuffer", "depth");
  const Image depth2 = run->read("gbuffer", "depth2");
  const Image normal2 = run->read("gbuffer", "normal2");
  const float far = run->renderer().camera().far;
  int covered = 0, open = 0;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      if (std::abs(depth.at(x, y) - 3.5f) < 1e-4f) {
        ++covered;
        ASSERT_NEAR(depth2.at(x, y), 4.0f, 1e-4f) << x << ", " << y;
        ASSERT_NEAR(normal2.at(x, y, 2), 1.0f, 1e-3f) << x << ", " << y;  // the wall's, toward the camera
      } else {
        ++open;
        ASSERT_NEAR(depth.at(x, y), 4.0f, 1e-4f) << x << ", " << y;
        ASSERT_EQ(depth2.at(x, y), far) << x << ", " << y;
        ASSERT_EQ(normal2.at(x, y, 2), 0.0f) << x << ", " << y;
      }
    }
  EXPECT_GT(covered, 200);  // the square spans about 17 x 17 pixels
  EXPECT_GT(open, 2000);
}

TEST(SecondLayer, SkipsSurfacesNearerThanTheSeparation) {
  auto run = make_run(plates_pipeline("{min_separation: 0.6}"));
  run->render(1);
  const Stats depth2 = channel_stats(run->read("gbuffer", "depth2"));
  EXPECT_EQ(depth2.min, run->renderer().camera().far);  // the wall is only 0.5 m behind the square
  EXPECT_EQ(depth2.max, run->renderer().camera().far);
}

TEST(SecondLayer, IsNeitherAllocatedNorDrawnUnlessRead) {
  const std::string gtao = "  - {name: ao, plugin: gtao, inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}\n";
  auto one_layer = make_run(plates_pipeline("{}", gtao));
  one_layer->render(1);
  EXPECT_FALSE(has(output_names(*one_layer), "gbuffer.depth2"));
  EXPECT_FALSE(has(output_names(*one_layer), "gbuffer.normal2"));
  EXPECT_TRUE(one_layer->renderer().timings().passes.front().sections_ms.empty());

  const std::string gtao_depth2 =
      "  - {name: ao, plugin: gtao, inputs: {depth: gbuffer.depth, normal: gbuffer.normal, depth2: gbuffer.depth2}}\n";
  auto two_layers = make_run(plates_pipeline("{}", gtao_depth2));
  two_layers->render(1);
  EXPECT_TRUE(has(output_names(*two_layers), "gbuffer.depth2"));
  EXPECT_FALSE(has(output_names(*two_layers), "gbuffer.normal2"));  // read by no pass
  const auto& sections = two_layers->renderer().timings().passes.front().sections_ms;
  EXPECT_EQ(sections.count("first layer"), 1u);
  EXPECT_EQ(sections.count("second layer"), 1u);
}

TEST(SecondLayer, PeelsAgainstTheFirstLayerEvenWhenNoPassReadsItsDepth) {
  // Only depth2 is read: the first layer's depth is drawn into a pooled target to peel against.
  auto run = make_run(plates_pipeline("{min_separation: 0.2}",
                                      "  - {name: ao, plugin: depth_only, inputs: {depth: gbuffer.depth2}}\n"));
  run->render(1);
  EXPECT_FALSE(has(output_names(*run), "gbuffer.depth"));
  const Image depth2 = run->read("gbuffer", "depth2");
  const glm::ivec2 centre = project(*run, {0.0f, 0.0f, 0.5f});
  EXPECT_NEAR(depth2.at(centre.x, centre.y), 4.0f, 1e-4f);
  EXPECT_EQ(depth2.at(2, 2), run->renderer().camera().far);
}

}  // namespace
}  // namespace aolab::test
