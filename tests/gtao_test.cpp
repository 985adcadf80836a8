// GTAO against the closed forms of the analytic scenes, its bent normal and its parameters.
#include "test_support.hpp"

#include "closed_forms.hpp"
#include "analytic_checks.hpp"
#include "slat_wall.hpp"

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
  auto run = make_run(gtao_pipeline("corner", kCornerFront, "{radius: 1.5, slices: 4, steps: 4}"));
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

TEST(Gtao, WithTheSecondLayerSeesTheSpaceBetweenTheLayersOpen) {
  const std::string params = "{radius: 1, slices: 4, steps: 8, layer_thickness: 0.1}";
  auto one_layer = slat_wall_run("gtao", params, false);
  const Image truth = slat_wall_truth(*one_layer);
  const WallMean one = wall_mean(*one_layer, truth);
  const WallMean two = wall_mean(*slat_wall_run("gtao", params, true), truth);
  // Measured: truth 0.888, one layer 0.790, two layers 0.926 (the taps step over part of the slat).
  ASSERT_GT(one.pixels, 1500);
  EXPECT_LT(one.visibility, one.truth - 0.08) << "as a height field the slat darkens the wall";
  EXPECT_GT(two.visibility, one.visibility + 0.1);
  EXPECT_NEAR(two.visibility, two.truth, 0.05);
  EXPECT_LE(two.abs_error, 0.06) << two.abs_error;
}

}  // namespace
}  // namespace aolab::test
