// The guard band: its size, the widened projection, and what it changes in a run: an occluder
// just off screen darkens the floor at the border as the reference does, and where nothing is
// off screen the visible frame's image is the one rendered without a band.
#include "pipeline/guard_band.hpp"
#include "reference/run_reference.hpp"
#include "scene/camera.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace aolab::test {
namespace {

TEST(GuardBand, RoundsEachSideUpToTheAlignment) {
  const EnlargedFrame none = enlarged_frame(640, 360, 0);
  EXPECT_EQ(none.width, 640);
  EXPECT_EQ(none.height, 360);
  EXPECT_FALSE(none.has_band());
  const EnlargedFrame tenth = enlarged_frame(640, 360, 0.1);  // 64 and 36 px asked
  EXPECT_EQ(tenth.band_x, 64);
  EXPECT_EQ(tenth.band_y, 64);
  EXPECT_EQ(tenth.width, 768);
  EXPECT_EQ(tenth.height, 488);
  EXPECT_EQ(enlarged_frame(64, 36, 0.01).band_x, kGuardBandAlignment);
}

TEST(GuardBand, WidenedProjectionKeepsEveryPixelCentre) {
  const CameraConfig pose{{1, 2, 5}, {0, 0.5f, 0}, {0, 1, 0}, 50, 0.1f, 100};
  const EnlargedFrame frame = enlarged_frame(160, 90, 0.2);
  const Camera visible = make_camera(pose, 160, 90);
  const Camera widened = widen_for_guard_band(visible, frame);
  const glm::vec4 point = visible.view * glm::vec4(0.7f, 0.3f, -0.4f, 1);
  const auto pixel = [](const Camera& camera, glm::vec4 view_point, glm::vec2 size) {
    const glm::vec4 clip = camera.projection * view_point;
    return (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size;
  };
  const glm::vec2 in_visible = pixel(visible, point, {160, 90});
  const glm::vec2 in_enlarged = pixel(widened, point, {frame.width, frame.height});
  EXPECT_NEAR(in_enlarged.x - static_cast<float>(frame.band_x), in_visible.x, 1e-3f);
  EXPECT_NEAR(in_enlarged.y - static_cast<float>(frame.band_y), in_visible.y, 1e-3f);
  // Pixels per metre at 1 m, which every pass reads as u_proj_scale, do not change either.
  EXPECT_NEAR(static_cast<float>(frame.height) / std::tan(widened.fov_y_rad * 0.5f),
              90.0f / std::tan(visible.fov_y_rad * 0.5f), 1e-2f);
}

TEST(GuardBand, VisibleRectangleScalesWithTheTexture) {
  const EnlargedFrame frame = enlarged_frame(64, 36, 0.1);  // 128 x 100, 32 px per side
  const PixelRectangle full = visible_rectangle(frame, 128, 100);
  EXPECT_EQ(full.x, 32);
  EXPECT_EQ(full.y, 32);
  EXPECT_EQ(full.width, 64);
  EXPECT_EQ(full.height, 36);
  const PixelRectangle half = visible_rectangle(frame, 64, 50);
  EXPECT_EQ(half.x, 16);
  EXPECT_EQ(half.width, 32);
  EXPECT_EQ(half.height, 18);
}

float max_difference(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  float largest = 0;
  for (std::size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i)
    largest = std::max(largest, std::abs(a.pixels[i] - b.pixels[i]));
  return largest;
}

std::string read_config(const std::string& technique) {
  std::ifstream in(AOLAB_SOURCE_DIR "/configs/" + technique + ".yaml");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A sphere on a floor, seen from above: off screen there is nothing but floor, and the radius
// keeps the taps within the full-resolution level of the depth pyramid, whose coarser levels
// approximate the floor's depth differently where there are pixels beyond the edge.
std::unique_ptr<PipelineRun> sphere_from_above(const std::string& technique, const std::string& guard_band) {
  auto run = make_run(read_config(technique), {"output.width=64", "output.height=36", "scene=sphere_on_plane",
                                               "camera.eye=[0, 9, 5]", "camera.target=[0, 0.5, 0]",
                                               "camera.fov_y_deg=40", "ao.radius=0.5",
                                               "output.guard_band=" + guard_band});
  run->render(1);
  return run;
}

TEST(GuardBand, VisibleImageIsUnchangedWhereNothingIsOffScreen) {
  for (const std::string technique : {"sao", "alchemy", "gtao"}) {
    SCOPED_TRACE(technique);
    const auto plain = sphere_from_above(technique, "0");
    const auto banded = sphere_from_above(technique, "0.1");
    EXPECT_EQ(banded->renderer().enlarged_frame().width, 128);
    const Image depth = plain->read("gbuffer", "depth");
    EXPECT_LT(max_difference(depth, banded->read("gbuffer", "depth")), 1e-5f * channel_stats(depth).max);
    EXPECT_LT(max_difference(plain->read("ao", "ao"), banded->read("ao", "ao")), 1e-3f);
    EXPECT_LT(max_difference(plain->read("blur", "ao"), banded->read("blur", "ao")), 1e-3f);
  }
}

// Scene `edge`: a box just outside the left edge of its main view, 16:9, beside visible floor; GTAO,
// the screen-space estimator nearest to the reference's occlusion.
std::unique_ptr<PipelineRun> edge_pipeline(const std::string& guard_band) {
  return make_run(read_config("gtao"), {"output.width=128", "output.height=72", "scene=edge", "camera.eye=[0, 1, 5]",
                                        "camera.target=[0, 1, 0]", "camera.fov_y_deg=50", "ao.radius=1",
                                        "output.guard_band=" + guard_band});
}

struct EdgeRun {
  std::unique_ptr<PipelineRun> run;
  Image ao;
  RunReference reference;
};

EdgeRun edge_run(const std::string& guard_band) {
  EdgeRun edge{edge_pipeline(guard_band), {}, {}};
  edge.run->render(1);
  edge.ao = edge.run->read("ao", "ao");
  edge.reference = reference_for_run(*edge.run, {64, 1.0f, Falloff::None}, {});
  return edge;
}

constexpr int kBorderColumns = 12;

// Floor pixels of the outer columns on the left that the box darkens in the reference, or all
// floor pixels of the outer columns on the right.
std::vector<glm::ivec2> border_pixels(const Image& reference, bool left) {
  std::vector<glm::ivec2> pixels;
  for (int y = 0; y < reference.height; ++y)
    for (int column = 0; column < kBorderColumns; ++column) {
      const int x = left ? column : reference.width - 1 - column;
      const float truth = reference.at(x, y);
      if (truth != kNoGeometry && (!left || truth < 0.95f)) pixels.emplace_back(x, y);
    }
  EXPECT_GT(pixels.size(), 5u);
  return pixels;
}

double mean_at(const Image& image, const std::vector<glm::ivec2>& pixels) {
  double sum = 0;
  for (const glm::ivec2 pixel : pixels) sum += image.at(pixel.x, pixel.y);
  return sum / static_cast<double>(pixels.size());
}

TEST(GuardBand, OccluderJustOffScreenDarkensTheBorderAsTheReferenceDoes) {
  const EdgeRun plain = edge_run("0");
  const EdgeRun banded = edge_run("0.1");
  // The reference is of the visible pixels alone, and the same with or without the band.
  EXPECT_EQ(banded.reference.visibility.width, 128);
  EXPECT_LT(max_difference(plain.reference.visibility, banded.reference.visibility), 1e-6f);

  const std::vector<glm::ivec2> occluded = border_pixels(plain.reference.visibility, true);
  const double truth = mean_at(plain.reference.visibility, occluded);
  const double without = mean_at(plain.ao, occluded), with = mean_at(banded.ao, occluded);
  EXPECT_LT(truth, 0.9);
  EXPECT_GT(without, truth + 0.08);  // the box is unseen
  EXPECT_LT(with, without - 0.05);   // seen in the band
  EXPECT_LT(std::abs(with - truth), 0.5 * std::abs(without - truth));
  // On the right, where nothing is off screen, the band changes nothing.
  const std::vector<glm::ivec2> right = border_pixels(plain.reference.visibility, false);
  EXPECT_NEAR(mean_at(banded.ao, right), mean_at(plain.ao, right), 1e-3);
}

TEST(GuardBand, RunReportsTheRenderedSize) {
  const std::filesystem::path out = temp_dir() / "run";
  const CommandResult result = run_cli("run " AOLAB_SOURCE_DIR "/configs/sao.yaml --size 64x36 --frames 1 --warmup 0 "
                                       "--set output.guard_band=0.1 --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("rendered 128 x 100: guard band 0.1, 32 x 32 px per side"), std::string::npos)
      << result.output;
  std::ifstream timings(out / "timings.json");
  const std::string json{std::istreambuf_iterator<char>(timings), std::istreambuf_iterator<char>()};
  EXPECT_NE(json.find("\"rendered_width\": 128"), std::string::npos) << json;
  EXPECT_EQ(read_png(out / "final.png").width, 64);
}

TEST(GuardBand, BadFractionIsRejectedBeforeRendering) {
  const CommandResult result =
      run_cli("run " AOLAB_SOURCE_DIR "/configs/sao.yaml --set output.guard_band=0.6 --out " + temp_dir().string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output,
            "--set output.guard_band=0.6: error: output.guard_band = 0.6 is out of range [0, 0.5] of the width and "
            "height per side\n");
}

}  // namespace
}  // namespace aolab::test
