// Foveated tap counts (docs/foveation.md): the count each tile runs against its formula, the
// option's validation, and what it does to a technique's image: nothing inside the inner angle,
// fewer taps (so a changed image) beyond it.
#include "io/config_error.hpp"
#include "pipeline/foveation_tiles.hpp"
#include "pipeline/pipeline_config.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace aolab::test {
namespace {

constexpr double kPi = 3.14159265358979;
constexpr int kWidth = 320;  // 10 x 6 tiles
constexpr int kHeight = 180;
constexpr double kFovY = 50;

std::string tap_count_pipeline(const std::string& foveation, const std::string& output = "") {
  return "output: {width: " + std::to_string(kWidth) + ", height: " + std::to_string(kHeight) + output +
         "}\nscene: plane\ncamera: {eye: [0, 2, 5], target: [0, 0, 0], fov_y_deg: " + std::to_string(kFovY) +
         "}\npasses:\n  - {name: taps, plugin: tap_count, params: {taps: 16}" + foveation + "}\n";
}

// The angle between the view ray through point (x, y) of the visible frame, in pixels, and the
// ray through (cx, cy), from the field of view alone.
double eccentricity_deg(double x, double y, double cx, double cy) {
  const double half_height = std::tan(kFovY * kPi / 360.0);
  const auto ray = [&](double px, double py) {
    const double rx = (2.0 * px / kWidth - 1.0) * half_height * kWidth / kHeight;
    const double ry = (2.0 * py / kHeight - 1.0) * half_height;
    const double length = std::sqrt(rx * rx + ry * ry + 1.0);
    return std::array{rx / length, ry / length, -1.0 / length};
  };
  const auto a = ray(x, y), b = ray(cx, cy);
  return std::acos(std::clamp(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], -1.0, 1.0)) * 180.0 / kPi;
}

// The share of the taps kept: 1 to the inner angle, min_fraction from the outer one, and between
// them the share's reciprocal (the spacing of the taps) linear in the angle.
double share(double eccentricity, double inner, double outer, double min_fraction) {
  const double outward = std::clamp((eccentricity - inner) / (outer - inner), 0.0, 1.0);
  return 1.0 / (1.0 + outward * (1.0 / min_fraction - 1.0));
}

int expected_count(int full, double share) { return std::max(1, static_cast<int>(std::ceil(full * share - 1e-3))); }

// The smallest eccentricity of the pixel centres of tile (tx, ty), by trying each.
double tile_eccentricity_deg(int tx, int ty, double cx, double cy) {
  double smallest = 180;
  for (int y = ty * kFoveationTileSize; y < std::min((ty + 1) * kFoveationTileSize, kHeight); ++y)
    for (int x = tx * kFoveationTileSize; x < std::min((tx + 1) * kFoveationTileSize, kWidth); ++x)
      smallest = std::min(smallest, eccentricity_deg(x + 0.5, y + 0.5, cx, cy));
  return smallest;
}

TEST(Foveation, EachTileRunsTheCountOfItsPixelNearestTheCentre) {
  const double cx = 0.3 * kWidth, cy = 0.6 * kHeight;
  auto run = make_run(tap_count_pipeline(", foveation: {center: [0.3, 0.6], inner_deg: 10, outer_deg: 30, min_fraction: 0.25}"));
  run->render(1);
  const Image count = run->read("taps", "count");
  int checked = 0, inner = 0, outer = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const double own = eccentricity_deg(x + 0.5, y + 0.5, cx, cy);
      ASSERT_GE(count.at(x, y), expected_count(16, share(own, 10, 30, 0.25))) << x << ", " << y;  // never fewer
      const double e = tile_eccentricity_deg(x / kFoveationTileSize, y / kFoveationTileSize, cx, cy);
      const double exact = 16 * share(e, 10, 30, 0.25);
      if (e > 10 && e < 30 && std::abs(exact - std::round(exact)) < 5e-3) continue;  // on a step: rounding decides
      ASSERT_EQ(count.at(x, y), expected_count(16, share(e, 10, 30, 0.25))) << x << ", " << y << ": " << e << " deg";
      ++checked;
      inner += e < 10;
      outer += e > 30;
    }
  EXPECT_GT(checked, kWidth * kHeight * 9 / 10);
  EXPECT_GT(inner, 4 * 32 * 32);  // the full count near the centre, 4 of 16 at the corner far from it
  EXPECT_GT(outer, 4 * 32 * 32);
  EXPECT_EQ(count.at(static_cast<int>(cx), static_cast<int>(cy)), 16);
  EXPECT_EQ(count.at(kWidth - 1, 0), 4);
}

TEST(Foveation, ATilesSmallestEccentricityIsItsPixelCentresSmallest) {
  // The host's closed form over the rectangle of a tile's pixel centres against a fine grid over
  // it: never above any grid point's, nor below the smallest by more than the grid's spacing.
  Camera camera;
  camera.projection = glm::perspective(glm::radians(50.0f), 16.0f / 9.0f, 0.1f, 100.0f);
  camera.projection[2][0] = 0.1f;  // an off-centre frustum, as a guard band's
  const PixelRectangle visible{0, 0, 1920, 1080};
  for (const glm::vec2 center : {glm::vec2(0.5f), glm::vec2(0.1f, 0.9f), glm::vec2(1.0f, 0.0f)}) {
    Foveation foveation;
    foveation.center = center;
    const glm::dvec3 center_ray = foveation_center_ray(foveation, camera, 1920, 1080, visible);
    for (const std::array tile : {std::array{0, 0, 32, 32}, {928, 512, 960, 544}, {1888, 1056, 1920, 1080},
                                  {192, 1056, 224, 1080}, {960, 0, 992, 32}}) {
      double grid = kPi;
      for (double y = tile[1] + 0.5; y <= tile[3] - 0.5; y += 0.25)
        for (double x = tile[0] + 0.5; x <= tile[2] - 0.5; x += 0.25) {
          const glm::dvec3 ray((x * 2 / 1920 - 1 + camera.projection[2][0]) / camera.projection[0][0],
                               (y * 2 / 1080 - 1) / camera.projection[1][1], -1);
          grid = std::min(grid, std::acos(std::clamp(glm::dot(glm::normalize(ray), center_ray), -1.0, 1.0)));
        }
      const double closed = smallest_eccentricity(camera, 1920, 1080, center_ray, tile[0], tile[1], tile[2], tile[3]);
      EXPECT_LE(closed, grid + 1e-9) << tile[0] << ", " << tile[1];
      EXPECT_GE(closed, grid - 2e-4) << tile[0] << ", " << tile[1];  // a quarter pixel is 2.1e-4 rad
    }
  }
}

TEST(Foveation, HalfWayOutTheSpacingHasGrownHalfWay) {
  // At 20 deg, half way from 10 to 30, the share is 1 / (1 + (4 - 1) / 2) = 0.4: 7 of 16 taps (6.4 up).
  EXPECT_DOUBLE_EQ(share(20, 10, 30, 0.25), 0.4);
  EXPECT_NEAR(foveated_share(Foveation{}, kPi / 9), 0.4, 1e-12);
  EXPECT_EQ(foveated_count(16, 0.4), 7);
  EXPECT_EQ(foveated_count(14, 0.25), 4);  // 3.5 up
  EXPECT_EQ(foveated_count(3, 0.25), 1);
}

TEST(Foveation, WithoutTheOptionEveryPixelRunsEveryTap) {
  auto run = make_run(tap_count_pipeline(""));
  run->render(1);
  const Stats count = channel_stats(run->read("taps", "count"));
  EXPECT_EQ(count.min, 16);
  EXPECT_EQ(count.max, 16);
}

TEST(Foveation, TheCentreIsOfTheVisibleFrameInsideAGuardBand) {
  auto run = make_run(tap_count_pipeline(", foveation: {center: [0, 0], inner_deg: 5, outer_deg: 6, min_fraction: 0.5}",
                                         ", guard_band: 0.25"));
  run->render(1);
  const Image count = run->renderer().read_visible(run->renderer().final_output());
  EXPECT_EQ(count.at(0, 0), 16);  // the visible frame's corner is the centre
  EXPECT_EQ(count.at(kWidth / 2, kHeight / 2), 8);
}

TEST(Foveation, TheViewerMovesTheCentreFromFrameToFrame) {
  auto run = make_run(tap_count_pipeline(", foveation: {inner_deg: 5, outer_deg: 6, min_fraction: 0.5}"));
  run->render(1);
  EXPECT_EQ(run->read("taps", "count").at(kWidth - 1, kHeight - 1), 8);
  run->set_foveation_center({1, 1});  // the mouse at the top right corner
  run->render(1);
  EXPECT_EQ(run->read("taps", "count").at(kWidth - 1, kHeight - 1), 16);
  EXPECT_EQ(run->read("taps", "count").at(kWidth / 2, kHeight / 2), 8);
}

// The location and message of the error that loading `yaml` gives.
std::string located_error(const std::string& yaml) {
  try {
    load_pipeline(write_file(temp_dir() / "foveated.yaml", yaml), {}, plugins(), builtin_scene_names());
  } catch (const ConfigError& error) {
    return std::to_string(error.location().line) + ":" + std::to_string(error.location().column) + ": " +
           error.message();
  }
  return "loaded";
}

std::string ao_pipeline(const std::string& foveation) {
  return "output: {width: 32, height: 18}\n"
         "camera: {eye: [0, 2, 5], target: [0, 0, 0], fov_y_deg: 50}\n"
         "passes:\n"
         "  - {name: gbuffer, plugin: gbuffer}\n"
         "  - name: ao\n"
         "    plugin: alchemy\n"
         "    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}\n"
         "    foveation: " + foveation + "\n";
}

TEST(Foveation, BadValuesNameTheirPlace) {
  EXPECT_EQ(located_error(ao_pipeline("{inner_deg: 30, outer_deg: 10}")),
            "8:43: ao.foveation: outer_deg (10) must exceed inner_deg (30)");
  EXPECT_EQ(located_error(ao_pipeline("{inner_deg: 40}")), "8:16: ao.foveation: outer_deg (30) must exceed inner_deg (40)");
  EXPECT_EQ(located_error(ao_pipeline("{min_fraction: 0}")),
            "8:31: ao.foveation.min_fraction = 0 is out of range (0, 1]: the share of the taps kept");
  EXPECT_EQ(located_error(ao_pipeline("{min_fraction: 1.5}")),
            "8:31: ao.foveation.min_fraction = 1.5 is out of range (0, 1]: the share of the taps kept");
  EXPECT_EQ(located_error(ao_pipeline("{center: [0.5, 1.2]}")), "8:31: ao.foveation.center[1] = 1.2 is out of range [0, 1]");
  EXPECT_EQ(located_error(ao_pipeline("{outer_deg: 200}")), "8:28: ao.foveation.outer_deg = 200 is out of range [0, 180] deg");
  EXPECT_TRUE(located_error(ao_pipeline("{inner: 10}")).starts_with("8:17: unknown key 'ao.foveation.inner'"));
  EXPECT_EQ(located_error(ao_pipeline("{}")), "loaded");
}

TEST(Foveation, APassWithoutTapsRefusesIt) {
  EXPECT_EQ(located_error("output: {width: 32, height: 18}\n"
                          "camera: {eye: [0, 2, 5], target: [0, 0, 0], fov_y_deg: 50}\n"
                          "passes:\n"
                          "  - {name: gbuffer, plugin: gbuffer}\n"
                          "  - {name: ao, plugin: alchemy, inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}\n"
                          "  - name: blur\n"
                          "    plugin: blur\n"
                          "    inputs: {ao: ao.ao, depth: gbuffer.depth}\n"
                          "    foveation: {inner_deg: 10}\n"),
            "9:16: plugin 'blur' has no tap count to foveate; remove blur.foveation");
}

TEST(Foveation, ABadValueOnTheCommandLineExitsWithTwo) {
  const CommandResult result = run_cli("run " AOLAB_SOURCE_DIR "/configs/alchemy.yaml --size 32x18 --frames 1 --warmup 0"
                                       " --out " + (temp_dir() / "out").string() + " --set ao.foveation.min_fraction=0");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, "--set ao.foveation.min_fraction=0: error: ao.foveation.min_fraction = 0 is out of range "
                           "(0, 1]: the share of the taps kept\n");
}

struct Technique {
  std::string plugin;
  std::string params;
};

std::ostream& operator<<(std::ostream& out, const Technique& technique) { return out << technique.plugin; }

// Each with a count large enough that a quarter of it is fewer taps.
const Technique kTechniques[] = {
    {"alchemy", "{radius: 1, samples: 16}"}, {"sao", "{radius: 1, samples: 16}"},
    {"ue4", "{radius: 1, samples: 16, steps: 2}"}, {"hbao", "{radius: 1, directions: 8}"},
    {"ssao", "{radius: 1, samples: 16}"}, {"gtao", "{radius: 1, slices: 2, steps: 8}"},
    {"vbao", "{radius: 1, slices: 2, steps: 8}"},
};

class FoveatedTechnique : public ::testing::TestWithParam<Technique> {};

Image render_ao(const Technique& technique, const std::string& foveation) {
  auto run = make_run("output: {width: " + std::to_string(kWidth) + ", height: " + std::to_string(kHeight) +
                      "}\nscene: default\ncamera: {eye: [3, 2, 3.5], target: [0, 0.4, 0], fov_y_deg: 50}\n"
                      "passes:\n  - {name: gbuffer, plugin: gbuffer}\n"
                      "  - {name: ao, plugin: " + technique.plugin + ", params: " + technique.params +
                      ", inputs: {depth: gbuffer.depth" + (technique.plugin == "sao" ? "" : ", normal: gbuffer.normal") +
                      "}" + foveation + "}\n");
  run->render(1);
  return run->read("ao", "ao");
}

TEST_P(FoveatedTechnique, KeepsTheCentreAndChangesThePeriphery) {
  const Image full = render_ao(GetParam(), "");
  const Image foveated = render_ao(GetParam(), ", foveation: {inner_deg: 10, outer_deg: 20, min_fraction: 0.25}");
  double inner_worst = 0;
  int occluded = 0, changed = 0;  // beyond the outer angle, where the full count finds occlusion
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const double e = eccentricity_deg(x + 0.5, y + 0.5, kWidth / 2.0, kHeight / 2.0);
      const double difference = std::abs(full.at(x, y) - foveated.at(x, y));
      if (e < 10) inner_worst = std::max(inner_worst, difference);
      if (e > 20 && full.at(x, y) < 0.98f) {
        ++occluded;
        changed += difference > 1e-3;
      }
    }
  EXPECT_EQ(inner_worst, 0);  // inside the inner angle every tile keeps every tap
  EXPECT_GT(occluded, 100);
  EXPECT_GT(changed, occluded / 3) << occluded;
}

INSTANTIATE_TEST_SUITE_P(Techniques, FoveatedTechnique, ::testing::ValuesIn(kTechniques),
                         [](const auto& info) { return info.param.plugin; });

}  // namespace
}  // namespace aolab::test
