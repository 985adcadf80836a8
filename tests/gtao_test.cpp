// GTAO against the closed forms of the analytic scenes, its bent normal and its parameters.
#include "test_support.hpp"

#include "closed_forms.hpp"
#include "analytic_checks.hpp"
#include "reference/run_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace aolab::test {
namespace {

std::string gtao_pipeline(const std::string& scene, const std::string& camera, const std::string& params) {
  return ao_pipeline("gtao", scene, camera, params);
}

// Per pixel, so the error includes the noise of the interleaved rotation (no blur). 4 slices of 4
// steps a side reach 0.015 on the corner and 0.037 on the sphere; 3 x 3 gives 0.019 and 0.048,
// 2 x 2 gives 0.028 and 0.089: the sphere, curved in every slice, needs the slices.
TEST(Gtao, MatchesTheCornerClosedFormAcrossTheFloor) {
  const double radius = 1.5;
  auto run = make_run(gtao_pipeline("corner", kCornerView, "{radius: 1.5, slices: 4, steps: 4}"));
  run->render(1);
  const FloorError error = floor_error(*run, distance_to_the_wall, [&](double d) { return corner_visibility(d, radius); }, 1e9);
  ASSERT_GT(error.pixels, 3000);
  EXPECT_LE(error.mean_abs, 0.05);
}

TEST(Gtao, MatchesTheSphereOnPlaneClosedForm) {
  // Within 2.2 m of the contact the whole sphere is nearer than 3.5 m, so the radius cuts nothing
  // and the closed form without a radius holds.
  auto run = make_run(gtao_pipeline("sphere_on_plane", kSphereView, "{radius: 3.5, slices: 4, steps: 4}"));
  run->render(1);
  const FloorError error = floor_error(*run, distance_to_the_contact, sphere_on_plane_visibility, 2.2);
  ASSERT_GT(error.pixels, 1000);
  EXPECT_LE(error.mean_abs, 0.05);
}

TEST(Gtao, TakesTheHorizonWhereTheWallCrossesTheRadius) {
  // Seen from the front, the wall's highest point within the radius lies between a tap inside it
  // and the next beyond. Taking only the taps, the floor came out brighter than the closed form
  // (mean error +0.0065, mean abs 0.0158); with the crossing it is -0.0020 and 0.0097.
  const double radius = 1.5;
  auto run = make_run(gtao_pipeline("corner", "{eye: [0, 1.5, 4], target: [0, 0.5, 0], fov_y_deg: 50}",
                                    "{radius: 1.5, slices: 4, steps: 4}"));
  run->render(1);
  const FloorError error = floor_error(*run, distance_to_the_wall, [&](double d) { return corner_visibility(d, radius); }, 1e9);
  ASSERT_GT(error.pixels, 2000);
  EXPECT_LE(error.mean_abs, 0.012);
  EXPECT_LE(std::abs(error.mean_signed), 0.004);
}

TEST(Gtao, KeepsAFlatPlaneUnoccludedAtAnyRadius) {
  // The normalisation by the open arcs makes a flat surface exactly 1 in every slice orientation.
  for (const std::string& camera : {kTopDown, kOblique})
    for (const char* radius : {"0.05", "0.5", "2"}) {
      auto run = make_run(gtao_pipeline("plane", camera, "{}"), {std::string("ao.radius=") + radius});
      run->render(1);
      EXPECT_GE(channel_stats(run->read("ao", "ao")).min, 0.98f) << camera << " radius " << radius;
    }
}

TEST(Gtao, BentNormalLeansAwayFromTheWall) {
  auto plane = make_run(gtao_pipeline("plane", kOblique, "{radius: 1}"));
  plane->render(1);
  EXPECT_GT(bent_normal_at(*plane, {0.0f, 0.0f, 2.0f}).y, 0.999f);  // open: the normal itself
  auto corner = make_run(gtao_pipeline("corner", kCornerView, "{radius: 1.5, slices: 4, steps: 4}"));
  corner->render(1);
  const glm::vec3 bent = bent_normal_at(*corner, {0.0f, 0.0f, 0.2f});
  EXPECT_NEAR(glm::length(bent), 1.0f, 1e-2f);
  EXPECT_GT(bent.z, 0.2f);  // the open directions lie away from the wall (+z)
  EXPECT_GT(bent.y, 0.5f);
}

TEST(Gtao, AoIsTheSameWhetherOrNotTheBentNormalIsRead) {
  // As the final pass GTAO has both outputs read; a blur after it reads only the AO.
  const std::string read_by_blur = "  - {name: blur, plugin: blur, inputs: {ao: ao.ao}}\n";
  auto with_bent = make_run(gtao_pipeline("corner", kCornerView, "{radius: 1}"));
  auto without = make_run(gtao_pipeline("corner", kCornerView, "{radius: 1}") + read_by_blur);
  with_bent->render(1);
  without->render(1);
  for (const Renderer::Output& output : without->renderer().outputs()) EXPECT_NE(output.slot, "bent_normal");
  EXPECT_EQ(with_bent->read("ao", "ao").pixels, without->read("ao", "ao").pixels);
}

// Mean visibility of the floor within 2.2 m of the sphere's contact point.
double floor_mean(const std::vector<std::string>& overrides) {
  auto run = make_run(gtao_pipeline("sphere_on_plane", kSphereView, "{radius: 3.5, slices: 4, steps: 4}"), overrides);
  run->render(1);
  const FloorError error = floor_error(*run, distance_to_the_contact, [](double) { return 0.0; }, 2.2);
  return error.mean_signed;
}

TEST(Gtao, FalloffAndThicknessLightenAsTheySay) {
  const double base = floor_mean({});
  EXPECT_GT(floor_mean({"ao.falloff=1"}), base + 0.02);    // far parts of the sphere fade out
  EXPECT_GT(floor_mean({"ao.thickness=0.5"}), base + 0.02);  // taps past the sphere pull horizons down
  EXPECT_LT(floor_mean({"ao.intensity=2"}), base - 0.02);
}

// A slat 0.2 m tall and 0.05 m thick whose back face is 0.35 m in front of a wall, seen head-on
// from 4 m with the radius reaching the wall behind it. As a height field the slat is solid down to
// the wall; with depth2 (the wall, 0.2 m past the slat's front) rays pass between them.
struct SlatWall {
  std::unique_ptr<PipelineRun> one_layer, two_layers;
  Image truth;
};

SlatWall slat_wall() {
  const std::string scene = write_file(temp_dir() / "slat.yaml",
                                       "instances:\n"
                                       "  - {name: wall, shape: plane, size: [8, 8], rotate_deg: [90, 0, 0]}\n"
                                       "  - {name: slat, shape: box, size: [4, 0.2, 0.05], translate: [0, 0, 0.4]}\n")
                                .string();
  const std::string head = "output: {width: 128, height: 96}\nscene: " + scene +
                           "\ncamera: {eye: [0, 0, 4], target: [0, 0, 0], fov_y_deg: 40}\npasses:\n"
                           "  - {name: gbuffer, plugin: gbuffer, params: {min_separation: 0.2}}\n"
                           "  - {name: ao, plugin: gtao, params: {radius: 1, slices: 4, steps: 8, layer_thickness: 0.1}, "
                           "inputs: {depth: gbuffer.depth, normal: gbuffer.normal";
  SlatWall slat{make_run(head + "}}\n"), make_run(head + ", depth2: gbuffer.depth2}}\n"), {}};
  slat.one_layer->render(1);
  slat.two_layers->render(1);
  slat.truth = reference_for_run(*slat.one_layer, {128, 1.0f, Falloff::None}, temp_dir()).visibility;
  return slat;
}

struct WallMeans {
  double one_layer = 0, two_layers = 0, truth = 0, two_layers_abs_error = 0;
  int pixels = 0;
};

// Over the wall within 0.6 m above and below the slat, away from the wall's ends.
WallMeans wall_means(const SlatWall& slat) {
  const Image depth = slat.one_layer->read("gbuffer", "depth");
  const Image one = slat.one_layer->read("ao", "ao");
  const Image two = slat.two_layers->read("ao", "ao");
  WallMeans means;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const glm::vec3 world = unproject(*slat.one_layer, {x, y}, depth.at(x, y));
      if (std::abs(world.z) > 1e-3f || std::abs(world.x) > 1.0f || std::abs(world.y) > 0.7f) continue;
      means.one_layer += one.at(x, y);
      means.two_layers += two.at(x, y);
      means.truth += slat.truth.at(x, y);
      means.two_layers_abs_error += std::abs(two.at(x, y) - slat.truth.at(x, y));
      ++means.pixels;
    }
  for (double* mean : {&means.one_layer, &means.two_layers, &means.truth, &means.two_layers_abs_error}) *mean /= means.pixels;
  return means;
}

TEST(Gtao, WithTheSecondLayerSeesTheSpaceBetweenTheLayersOpen) {
  const WallMeans means = wall_means(slat_wall());
  // Measured: truth 0.888, one layer 0.790, two layers 0.926 (the taps step over part of the slat).
  ASSERT_GT(means.pixels, 1500);
  EXPECT_LT(means.one_layer, means.truth - 0.08) << "as a height field the slat darkens the wall";
  EXPECT_GT(means.two_layers, means.one_layer + 0.1);
  EXPECT_NEAR(means.two_layers, means.truth, 0.05);
  EXPECT_LE(means.two_layers_abs_error, 0.06) << means.two_layers_abs_error;
}

}  // namespace
}  // namespace aolab::test
