// Temporal accumulation: on a still camera it averages the frames' rotated noise away; on a moving
// one it keeps the history only where the reprojected depth agrees, so edges do not smear.
#include "test_pipelines.hpp"
#include "test_support.hpp"

#include "metrics/error_metrics.hpp"
#include "reference/run_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aolab::test {
namespace {

// GTAO at 1 slice per frame as `raw`, then (with `temporal`) its accumulation as `ao`.
std::string gtao_pipeline(const std::string& camera, bool temporal = true) {
  return "output: {width: 96, height: 64}\nscene: box\ncamera: " + camera +
         "\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n"
         "  - {name: raw, plugin: gtao, params: {radius: 0.5, slices: 1, steps: 4}, "
         "inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}\n" +
         (temporal ? "  - {name: ao, plugin: temporal, inputs: {ao: raw.ao, depth: gbuffer.depth}}\n" : "");
}

double rmse_against(const RunReference& reference, const Image& ao) {
  return compare_ao(reference.visibility, ao, geometry_mask(reference.visibility), &reference.depth).all[kRmse];
}

TEST(Temporal, ConvergesOnAStillCamera) {
  auto run = make_run(gtao_pipeline(kBoxView));
  run->render(1);
  const RunReference reference = reference_for_run(*run, {128, 0.5f, Falloff::None}, {});
  const Image first = run->read("ao", "ao");
  EXPECT_EQ(first.pixels, run->read("raw", "ao").pixels);  // nothing to accumulate yet
  const double one_frame = rmse_against(reference, first);
  run->render(7);
  const double eight_frames = rmse_against(reference, run->read("ao", "ao"));
  EXPECT_LT(eight_frames, 0.8 * one_frame) << "1 frame " << one_frame << ", 8 frames " << eight_frames;
}

TEST(Temporal, LeavesASinglePassPipelinesNoiseAlone) {
  // Without a temporal pass u_frame stays 0: every frame is the first.
  auto run = make_run(gtao_pipeline(kBoxView, false));
  run->render(1);
  const Image first = run->read("raw", "ao");
  run->render(3);
  EXPECT_EQ(first.pixels, run->read("raw", "ao").pixels);
}

// Pixel of `world` in a camera's image of `size` pixels, x right and y up.
glm::vec2 pixel_in(const Camera& camera, glm::vec3 world, glm::vec2 size) {
  const glm::vec4 clip = camera.projection * camera.view * glm::vec4(world, 1.0f);
  return (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size;
}

float view_depth(const Camera& camera, glm::vec3 world) { return -(camera.view * glm::vec4(world, 1.0f)).z; }

TEST(Temporal, RejectsTheHistoryOfAnotherSurfaceWhenTheCameraMoves) {
  auto run = make_run(gtao_pipeline(kBoxView));
  run->render(1);
  const Camera before = run->renderer().camera();
  const Image depth_before = run->read("gbuffer", "depth"), ao_before = run->read("raw", "ao");
  run->set_camera({{0.6f, 2.5f, 4}, {0.6f, 0.3f, 0}, {0, 1, 0}, 50});
  run->render(1);
  const Image depth = run->read("gbuffer", "depth");
  const Image input = run->read("raw", "ao"), output = run->read("ao", "ao");
  const glm::vec2 size(depth.width, depth.height);
  int uncovered = 0, kept = 0, accumulated = 0;  // kept: the same surface, with another AO before
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const float z = depth.at(x, y);
      if (z >= run->renderer().camera().far * 0.9999f) continue;
      const glm::vec3 world = unproject(*run, {x, y}, z);
      const glm::ivec2 seen(glm::floor(pixel_in(before, world, size)));
      if (seen.x < 0 || seen.y < 0 || seen.x >= depth.width || seen.y >= depth.height) continue;
      const float expected = view_depth(before, world);
      const float mismatch = std::abs(depth_before.at(seen.x, seen.y) - expected) / expected;
      if (mismatch > 0.1f) {  // another surface was there: the box, now moved off this floor
        ++uncovered;
        EXPECT_EQ(output.at(x, y), input.at(x, y)) << "at " << x << ", " << y;
      } else if (mismatch < 0.005f && std::abs(ao_before.at(seen.x, seen.y) - input.at(x, y)) > 0.05f) {
        ++kept;
        accumulated += std::abs(output.at(x, y) - input.at(x, y)) > 0.01f;
      }
    }
  EXPECT_GT(uncovered, 30);
  EXPECT_GT(kept, 100);
  EXPECT_GT(accumulated, kept * 3 / 4);
}

}  // namespace
}  // namespace aolab::test
