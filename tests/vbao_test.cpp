// Visibility-bitmask AO against the closed forms of the analytic scenes, behind a thin pole, its
// variants, its bent normal, its parameters and its second depth layer.
#include "test_support.hpp"

#include "analytic_checks.hpp"
#include "closed_forms.hpp"
#include "slat_wall.hpp"
#include "reference/run_reference.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace aolab::test {
namespace {

std::string vbao_pipeline(const std::string& scene, const std::string& camera, const std::string& params) {
  return ao_pipeline("vbao", scene, camera, params);
}

// 10 m of thickness behind every tap: the depth buffer as a height field, as gtao takes it.
const std::string kThick = "thickness: 10, slices: 4, steps: 4";

// Per pixel (no blur), 96x72, 4 slices of 4 steps: on the corner's floor 0.05 to 1.2 m from the
// wall mean |error| 0.034 (signed +0.021), on the sphere's within 2.2 m 0.037 (-0.004).
TEST(Vbao, MatchesTheCornerClosedFormAtLargeThickness) {
  const double radius = 1.5;
  auto run = make_run(vbao_pipeline("corner", kCornerView, "{radius: 1.5, " + kThick + "}"));
  run->render(1);
  const FloorError error = floor_error(*run, distance_to_the_wall, [&](double d) { return corner_visibility(d, radius); },
                                       1.2, 0.05);
  ASSERT_GT(error.pixels, 1500);
  EXPECT_LE(error.mean_abs, 0.05);
}

TEST(Vbao, MatchesTheSphereOnPlaneClosedFormAtLargeThickness) {
  // Within 2.2 m of the contact the whole sphere is nearer than 3.5 m (as for gtao).
  auto run = make_run(vbao_pipeline("sphere_on_plane", kSphereView, "{radius: 3.5, " + kThick + "}"));
  run->render(1);
  const FloorError error = floor_error(*run, distance_to_the_contact, sphere_on_plane_visibility, 2.2);
  ASSERT_GT(error.pixels, 1000);
  EXPECT_LE(error.mean_abs, 0.05);
}

TEST(Vbao, KeepsAFlatPlaneUnoccludedAtAnyRadius) {
  for (const std::string& camera : {kTopDown, kOblique})
    for (const char* rounding : {"touched", "half", "covered"}) {
      auto run = make_run(vbao_pipeline("plane", camera, std::string("{radius: 2, rounding: ") + rounding + "}"));
      run->render(1);
      EXPECT_GE(channel_stats(run->read("ao", "ao")).min, 0.98f) << camera << " " << rounding;
    }
}

// The poles scene's wall (z = 0) at heights 1.1 to 1.9 m, where the floor is beyond a 1 m radius,
// and within 0.2 m of x = 0 behind the middle pole (at x = 0, z = 0.4, 5 cm across): the mean
// occlusion there, and an upper bound on the truth's, the form factor r d / (x^2 + d^2) of each
// infinitely long pole at distance d from the wall and x across.
struct WallOcclusion {
  double technique = 0;
  double truth_bound = 0;
  int pixels = 0;
};

WallOcclusion occlusion_behind_the_middle_pole(const std::string& plugin, const std::string& params) {
  auto run = make_run(ao_pipeline(plugin, "poles", "{view: front}", params, 160, 120));
  run->render(1);
  const Image depth = run->read("gbuffer", "depth");
  const Image ao = run->read("ao", "ao");
  WallOcclusion occlusion;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const glm::vec3 world = unproject(*run, {x, y}, depth.at(x, y));
      if (std::abs(world.z) > 1e-3f || world.y < 1.1f || world.y > 1.9f || std::abs(world.x) > 0.2f) continue;
      for (int pole = -4; pole <= 4; ++pole) {
        const double across = world.x - 0.4 * pole;
        occlusion.truth_bound += 0.025 * 0.4 / (across * across + 0.4 * 0.4);
      }
      occlusion.technique += 1.0 - ao.at(x, y);
      ++occlusion.pixels;
    }
  occlusion.technique /= occlusion.pixels;
  occlusion.truth_bound /= occlusion.pixels;
  return occlusion;
}

// At 160x120, 4 x 8, R 1 m: vbao at 1 cm darkens that wall by 0.022, under the bound 0.169; gtao
// by 0.440.
TEST(Vbao, ThinPolesAtThicknessNearZeroOccludeNoMoreThanTheTruth) {
  const WallOcclusion vbao = occlusion_behind_the_middle_pole("vbao", "{radius: 1, thickness: 0.01, slices: 4, steps: 8}");
  ASSERT_GT(vbao.pixels, 100);
  EXPECT_LE(vbao.technique, vbao.truth_bound);
  // gtao, which takes the pole as infinitely thick, darkens the same wall past that bound.
  const WallOcclusion gtao = occlusion_behind_the_middle_pole("gtao", "{radius: 1, slices: 4, steps: 8}");
  EXPECT_GT(gtao.technique, 2 * gtao.truth_bound);
}

// Mean visibility of the floor within 2.2 m of the sphere's contact point.
double floor_mean(const std::vector<std::string>& overrides) {
  auto run = make_run(vbao_pipeline("sphere_on_plane", kSphereView, "{radius: 3.5, slices: 4, steps: 4}"), overrides);
  run->render(1);
  return floor_error(*run, distance_to_the_contact, [](double) { return 0.0; }, 2.2).mean_signed;
}

TEST(Vbao, ThicknessRoundingAndIntensityDarkenAsTheySay) {
  EXPECT_LT(floor_mean({"ao.thickness=2"}), floor_mean({"ao.thickness=0.1"}) - 0.02);
  const double half = floor_mean({});
  EXPECT_LT(floor_mean({"ao.rounding=touched"}), half - 0.005);
  EXPECT_GT(floor_mean({"ao.rounding=covered"}), half + 0.005);
  EXPECT_LT(floor_mean({"ao.intensity=2"}), half - 0.02);
}

TEST(Vbao, UniformSectorsOverweighTheDirectionsTowardTheEye) {
  // Every slice holds v, so directions near it are where slices crowd; the cosine-weighted measure
  // |sin h| cos(h - gamma) dh counts them least, equal angles as much as any. Those directions are
  // open, so uniform sectors make the corner's floor brighter than the closed form, which the
  // cosine-weighted ones match (mean error +0.021 against +0.051 at 96x72, 4 x 4).
  const double radius = 1.5;
  const auto corner = [&](double d) { return corner_visibility(d, radius); };
  auto cosine = make_run(vbao_pipeline("corner", kCornerView, "{radius: 1.5, " + kThick + "}"));
  auto uniform = make_run(vbao_pipeline("corner", kCornerView, "{radius: 1.5, weighting: uniform, " + kThick + "}"));
  cosine->render(1);
  uniform->render(1);
  const FloorError cosine_error = floor_error(*cosine, distance_to_the_wall, corner, 1.2, 0.05);
  const FloorError uniform_error = floor_error(*uniform, distance_to_the_wall, corner, 1.2, 0.05);
  EXPECT_LT(std::abs(cosine_error.mean_signed), 0.03);
  EXPECT_GT(uniform_error.mean_signed, cosine_error.mean_signed + 0.02);
}

TEST(Vbao, BentNormalLeansAwayFromTheWall) {
  auto plane = make_run(vbao_pipeline("plane", kOblique, "{radius: 1}"));
  plane->render(1);
  EXPECT_GT(bent_normal_at(*plane, {0.0f, 0.0f, 2.0f}).y, 0.999f);  // open: the normal itself
  auto corner = make_run(vbao_pipeline("corner", kCornerView, "{radius: 1.5, " + kThick + "}"));
  corner->render(1);
  const glm::vec3 bent = bent_normal_at(*corner, {0.0f, 0.0f, 0.2f});
  EXPECT_NEAR(glm::length(bent), 1.0f, 1e-2f);
  EXPECT_GT(bent.z, 0.2f);  // the open directions lie away from the wall (+z)
  EXPECT_GT(bent.y, 0.5f);
}

TEST(Vbao, AoIsTheSameWhetherOrNotTheBentNormalIsRead) {
  const std::string read_by_blur = "  - {name: blur, plugin: blur, inputs: {ao: ao.ao}}\n";
  auto with_bent = make_run(vbao_pipeline("corner", kCornerView, "{radius: 1}"));
  auto without = make_run(vbao_pipeline("corner", kCornerView, "{radius: 1}") + read_by_blur);
  with_bent->render(1);
  without->render(1);
  EXPECT_EQ(with_bent->read("ao", "ao").pixels, without->read("ao", "ao").pixels);
}

// The slat in front of the wall, against the 128-ray reference (4 x 8, R 1 m). Measured: truth
// 0.888; one layer as a height field (10 m along the view) 0.790; with depth2 at 0.1 m 0.915
// (mean |error| 0.029), the wall (on the shaded point's tangent plane) setting no sectors, so that
// one layer at 0.1 m gives the same 0.915: thickness already opens what lies behind a tap, and
// what the second layer adds is the occluders behind it (the next test).
TEST(Vbao, WithTheSecondLayerTheSpaceBetweenTheLayersIsOpen) {
  const std::string thick = "{radius: 1, slices: 4, steps: 8, thickness: 10, thickness_along: view}";
  const std::string thin = "{radius: 1, slices: 4, steps: 8, thickness: 0.1, thickness_along: view}";
  auto height_field = slat_wall_run("vbao", thick, false);
  const Image truth = slat_wall_truth(*height_field);
  const WallMean one = wall_mean(*height_field, truth);
  const WallMean two = wall_mean(*slat_wall_run("vbao", thin, true), truth);
  const WallMean thin_one = wall_mean(*slat_wall_run("vbao", thin, false), truth);
  ASSERT_GT(one.pixels, 1500);
  EXPECT_LT(one.visibility, one.truth - 0.08) << "as a height field the slat darkens the wall";
  EXPECT_GT(two.visibility, one.visibility + 0.1);
  EXPECT_NEAR(two.visibility, two.truth, 0.05);
  EXPECT_LE(two.abs_error, 0.06) << two.abs_error;
  EXPECT_NEAR(two.visibility, thin_one.visibility, 0.005);
}

// An ao_pipeline whose AO pass also reads the G-buffer's second layer, depth2 and normal2.
std::string with_second_layer(std::string pipeline) {
  const std::string inputs = "normal: gbuffer.normal";
  return pipeline.replace(pipeline.find(inputs), inputs.size(), inputs + ", depth2: gbuffer.depth2, normal2: gbuffer.normal2");
}

// A box 1.8 m wide and 0.8 m tall on a floor under a tabletop 1.6 m wide at 1.5 m, seen from 6 m
// above: the tabletop hides the box, and lies beyond the radius (1 m) of the floor beside it; the
// box's top, the second layer there, is within it. Over the floor within 0.5 m of the box's sides.
struct HiddenBox {
  double one_layer = 0, two_layers = 0, truth = 0;
  int pixels = 0;
};

HiddenBox floor_beside_the_hidden_box() {
  const std::string scene = write_file(temp_dir() / "table.yaml",
                                       "instances:\n"
                                       "  - {name: floor, shape: plane, size: [8, 8]}\n"
                                       "  - {name: top, shape: box, size: [1.6, 0.02, 1.6], translate: [0, 1.5, 0]}\n"
                                       "  - {name: box, shape: box, size: [1.8, 0.8, 1.8], translate: [0, 0.4, 0]}\n")
                                .string();
  const std::string one_layer = ao_pipeline("vbao", scene, kTopDown, "{radius: 1, slices: 4, steps: 8, thickness: 1}", 128, 96);
  auto one = make_run(one_layer);
  auto two = make_run(with_second_layer(one_layer));
  one->render(1);
  two->render(1);
  const Image truth = reference_for_run(*one, {128, 1.0f, Falloff::None}, temp_dir()).visibility;
  const Image depth = one->read("gbuffer", "depth");
  const Image one_ao = one->read("ao", "ao"), two_ao = two->read("ao", "ao");
  HiddenBox box;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const glm::vec3 world = unproject(*one, {x, y}, depth.at(x, y));
      const float from_centre = std::max(std::abs(world.x), std::abs(world.z));
      if (std::abs(world.y) > 1e-3f || from_centre > 1.4f) continue;  // the floor beside the box
      box.one_layer += one_ao.at(x, y);
      box.two_layers += two_ao.at(x, y);
      box.truth += truth.at(x, y);
      ++box.pixels;
    }
  for (double* mean : {&box.one_layer, &box.two_layers, &box.truth}) *mean /= box.pixels;
  return box;
}

TEST(Vbao, WithTheSecondLayerOccludersHiddenBehindTheFirstCount) {
  const HiddenBox box = floor_beside_the_hidden_box();
  // Measured (4 x 8, R 1 m, thickness 1 m): truth 0.789, one layer 0.926, two layers 0.805.
  ASSERT_GT(box.pixels, 500);
  EXPECT_GT(box.one_layer, box.truth + 0.1) << "one layer sees only the tabletop, beyond the radius";
  EXPECT_LT(box.two_layers, box.one_layer - 0.1);
  EXPECT_NEAR(box.two_layers, box.truth, 0.03);
}

// On the corner no pixel has a second surface (sky behind the floor and the wall): wiring depth2
// must leave every pixel as it is.
TEST(Vbao, WithoutASecondSurfaceTheSecondLayerChangesNothing) {
  const std::string one_layer = vbao_pipeline("corner", kCornerView, "{radius: 1.5, slices: 2, steps: 6}");
  auto one = make_run(one_layer);
  auto two = make_run(with_second_layer(one_layer));
  one->render(1);
  two->render(1);
  EXPECT_EQ(channel_stats(two->read("gbuffer", "depth2")).min, two->renderer().camera().far);
  const Image ao = one->read("ao", "ao");
  EXPECT_LT(channel_stats(ao).min, 0.7f) << "the corner occludes";
  EXPECT_EQ(ao.pixels, two->read("ao", "ao").pixels);
}

}  // namespace
}  // namespace aolab::test
