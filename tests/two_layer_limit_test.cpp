// The two-layer screen-space limit: the height field of the depth buffer and of the G-buffer's
// second layer. A wall, a 1 m square 0.5 m in front of it, and a 0.1 m deep box on the wall that
// the square hides from the camera: one layer cannot see the box; two layers can, and leave the
// space between the square and the wall open. The box is hidden, so the G-buffer without it is
// the same and the truth's change is the box's own occlusion.
#include "reference/pixel_geometry.hpp"
#include "reference_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace aolab::test {
namespace {

constexpr float kSeparation = 0.3f;  // the G-buffer's default
constexpr float kBoxDepth = 0.1f;

// Head-on from 4 m: the wall at view depth 4, the square at 3.5, the box's front at 3.9. gtao reads
// depth2, so the G-buffer peels the second layer.
std::unique_ptr<PipelineRun> hidden_box_run(bool with_box = true) {
  const std::string scene = write_file(temp_dir() / "hidden-box.yaml",
                                       std::string("instances:\n"
                                                   "  - {name: wall, shape: plane, size: [8, 8], rotate_deg: [90, 0, 0]}\n"
                                                   "  - {name: square, shape: plane, size: [1, 1], rotate_deg: [90, 0, 0], "
                                                   "translate: [0, 0, 0.5]}\n") +
                                           (with_box ? "  - {name: box, shape: box, size: [0.9, 0.9, 0.1], "
                                                       "translate: [0, 0, 0.05]}\n"
                                                     : ""))
                                .string();
  auto run = make_run("output: {width: 96, height: 72}\nscene: " + scene +
                      "\ncamera: {eye: [0, 0, 4], target: [0, 0, 0], fov_y_deg: 40}\n"
                      "passes:\n  - {name: gbuffer, plugin: gbuffer}\n"
                      "  - {name: ao, plugin: gtao, params: {radius: 1}, inputs: {depth: gbuffer.depth, "
                      "normal: gbuffer.normal, depth2: gbuffer.depth2}}\n");
  run->render(1);
  return run;
}

ReferenceSettings limit(float thickness, int layers = 1, int rays = 64) {
  ReferenceSettings settings{rays, 1.0f, Falloff::None, Occluders::ScreenSpace, thickness};
  settings.layers = layers;
  settings.min_separation = kSeparation;
  return settings;
}

// The wall's pixels beside the square (which hides |x|, |y| < 0.57 of it), near the hidden box.
std::vector<double> wall_near_box(const std::vector<TracedPixel>& pixels) {
  std::vector<double> visibility;
  for (const TracedPixel& pixel : pixels)
    if (std::abs(pixel.world.z) < 1e-3f && std::max(std::abs(pixel.world.x), std::abs(pixel.world.y)) < 0.8f)
      visibility.push_back(pixel.visibility);
  return visibility;
}

double mean(const std::vector<double>& values) {
  double sum = 0;
  for (double value : values) sum += value;
  return sum / static_cast<double>(values.size());
}

std::vector<double> minus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> difference(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) difference[i] = a[i] - b[i];
  return difference;
}


// Embree's second layer along each pixel's eye ray is the one the G-buffer peels by rasterization.
TEST(TwoLayerLimit, TheSecondLayerIsTheGBuffersDepth2) {
  auto run = hidden_box_run();
  const Image depth = run->read("gbuffer", "depth");
  const Image depth2 = run->read("gbuffer", "depth2");
  const Camera& camera = run->renderer().camera();
  const RayScene rays(run->scene());
  const SurfaceLayer second = second_layer_points(rays, camera, depth, kSeparation);
  int on_box = 0, on_wall = 0, none = 0;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const std::optional<SurfacePoint>& point = second[static_cast<std::size_t>(y) * depth.width + x];
      if (depth2.at(x, y) == camera.far) {
        ASSERT_FALSE(point) << x << ", " << y;
        ++none;
        continue;
      }
      ASSERT_TRUE(point) << x << ", " << y;
      ASSERT_NEAR(point->depth, depth2.at(x, y), 1e-3f) << x << ", " << y;
      ASSERT_NEAR(point->normal.z, 1.0f, 1e-4f) << x << ", " << y;  // the box's front and the wall face the camera
      (std::abs(point->depth - (4.0f - kBoxDepth)) < 1e-3f ? on_box : on_wall)++;
    }
  EXPECT_GT(on_box, 450);   // the box's front spans about 23 x 23 pixels
  EXPECT_GT(on_wall, 150);  // the rest of the square's 28 x 28
  EXPECT_GT(none, 5000);
}

TEST(TwoLayerLimit, SeesTheHiddenBoxAndLeavesTheGapBetweenTheLayersOpen) {
  auto run = hidden_box_run();
  const ReferenceSettings truth_settings{256, 1.0f, Falloff::None};
  const auto truth = wall_near_box(trace(*run, truth_settings));
  const auto without_box = wall_near_box(trace(*hidden_box_run(false), truth_settings));
  const auto infinite = wall_near_box(trace(*run, limit(std::numeric_limits<float>::infinity(), 1, 256)));
  const auto one = wall_near_box(trace(*run, limit(kBoxDepth, 1, 256)));
  const auto two = wall_near_box(trace(*run, limit(kBoxDepth, 2, 256)));
  ASSERT_GT(truth.size(), 700u);
  ASSERT_EQ(without_box.size(), truth.size());
  ASSERT_EQ(two.size(), truth.size());
  for (std::size_t i = 0; i < two.size(); ++i) {
    // A second layer only adds occluders, and only within what an infinite first layer blocks.
    ASSERT_LE(two[i], one[i]) << i;
    ASSERT_GE(two[i], infinite[i]) << i;
  }
  // One layer of infinite thickness blocks the open space behind the square; two layers open it.
  EXPECT_GT(mean(minus(two, infinite)), 0.05);
  // What the hidden box takes away from the truth, one layer misses and two layers see.
  const std::vector<double> box_occlusion = minus(without_box, truth), seen = minus(one, two);
  EXPECT_GT(mean(box_occlusion), 0.02);
  // The box's edges are where its pixels' centres are, and a pixel is a third of the 0.12 m between
  // the box and the nearest wall pixels: two layers see 0.75 of its occlusion here, never more.
  EXPECT_GT(mean(seen), 0.6 * mean(box_occlusion));
  EXPECT_LT(mean(seen), 1.05 * mean(box_occlusion));
}

TEST(TwoLayerLimit, IsCachedApartFromTheOneLayerLimitAndBySeparation) {
  const auto cache = temp_dir();
  auto run = hidden_box_run();
  const RunReference one = reference_for_run(*run, limit(0.2f), cache);
  const RunReference two = reference_for_run(*run, limit(0.2f, 2), cache);
  EXPECT_FALSE(two.from_cache);
  EXPECT_NE(one.cache_file, two.cache_file);
  EXPECT_NE(one.visibility.pixels, two.visibility.pixels);
  EXPECT_TRUE(reference_for_run(*run, limit(0.2f), cache).from_cache);
  EXPECT_TRUE(reference_for_run(*run, limit(0.2f, 2), cache).from_cache);
  ReferenceSettings farther = limit(0.2f, 2);
  farther.min_separation = 0.6f;
  EXPECT_FALSE(reference_for_run(*run, farther, cache).from_cache);
}

TEST(TwoLayerLimit, AnEntrysHeaderNamesItsLayers) {
  const EntryLabel one = entry_label("k", limit(0.2f), 4, 4);
  const EntryLabel two = entry_label("k", limit(0.2f, 2), 4, 4);
  EXPECT_NE(one.lines.find("\nlayers 1\n"), std::string::npos) << one.lines;
  EXPECT_NE(two.lines.find("\nlayers 2\nmin_separation 0.300000012\n"), std::string::npos) << two.lines;
  const Image visibility{4, 4, 1, std::vector<float>(16, 0.5f)};
  const auto served = decode_entry(encode_entry(one, visibility), "k", &two);
  ASSERT_TRUE(std::holds_alternative<EntryProblem>(served));
  EXPECT_EQ(std::get<EntryProblem>(served).what, "computed for another request (screen-space-limit, size 4x4, rays 64)");
}

}  // namespace
}  // namespace aolab::test
