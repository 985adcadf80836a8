// UE4-style paired-horizon AO on the smallest scenes that show each property.
#include "test_pipelines.hpp"
#include "test_support.hpp"

#include "gl/readback.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace aolab::test {
namespace {

std::string ue4_pipeline(const std::string& scene, const std::string& camera, const std::string& params = "{}") {
  return ao_pipeline("ue4", scene, camera, params, 96, 64);
}
// The contact tests use 0.5 m: at 96x64 the study's 0.05 m spans under one pixel on this view.
const std::string kCreaseRadius = "{radius: 0.5}";

// Mean of the AO over the pixels within `half` pixels of `center`, clipped to the image (the
// per-pixel rotation makes single pixels noisy by design; a blur averages them the same way).
float neighbourhood_mean(const Image& ao, glm::ivec2 center, int half) {
  double sum = 0.0;
  int count = 0;
  for (int y = std::max(0, center.y - half); y <= std::min(ao.height - 1, center.y + half); ++y)
    for (int x = std::max(0, center.x - half); x <= std::min(ao.width - 1, center.x + half); ++x) {
      sum += ao.at(x, y);
      ++count;
    }
  return static_cast<float>(sum / count);
}

TEST(UE4, FlatPlaneFacingTheCameraIsUnoccluded) {
  for (const char* radius : {"0.05", "0.5", "2"}) {
    auto run = make_run(ue4_pipeline("plane", kTopDown), {std::string("ao.radius=") + radius});
    run->render(1);
    const Stats ao = channel_stats(run->read("ao", "ao"));
    EXPECT_GE(ao.min, 0.98f) << "radius " << radius;
    EXPECT_LE(ao.max, 1.0f) << "radius " << radius;
  }
}

TEST(UE4, ObliqueFloorHasNoSelfOcclusion) {
  for (const char* radius : {"0.05", "0.5", "2"}) {
    auto run = make_run(ue4_pipeline("plane", kOblique), {std::string("ao.radius=") + radius, "ao.samples=16"});
    run->render(1);
    EXPECT_GE(channel_stats(run->read("ao", "ao")).min, 0.98f) << "radius " << radius;
  }
}

TEST(UE4, BoxOnTheFloorDarkensTheContactCrease) {
  auto run = make_run(ue4_pipeline("box", kBoxView, kCreaseRadius));
  run->render(1);
  const Image ao = run->read("ao", "ao");
  // The unit box sits on [-0.5, 0.5]^2; its front face is at z = 0.5.
  const glm::ivec2 crease = project(*run, {0.0f, 0.02f, 0.53f});
  const glm::ivec2 open_floor = project(*run, {0.0f, 0.0f, 2.2f});  // 1.7 m in front of the face
  EXPECT_LT(ao.at(crease.x, crease.y), 0.8f);
  EXPECT_LT(neighbourhood_mean(ao, crease, 1), 0.8f);
  EXPECT_GT(ao.at(open_floor.x, open_floor.y), 0.95f);
  EXPECT_GT(neighbourhood_mean(ao, open_floor, 2), 0.95f);
}

TEST(UE4, StaysInUnitRangeWithSky) {
  for (const char* radius : {"0.05", "1", "20"}) {
    auto run = make_run(ue4_pipeline("default", kWithSky),
                        {std::string("ao.radius=") + radius, "ao.intensity=4", "ao.power=8"});
    run->render(1);
    const Image ao = run->read("ao", "ao");
    const Stats stats = channel_stats(ao);
    EXPECT_GE(stats.min, 0.0f) << "radius " << radius;
    EXPECT_LE(stats.max, 1.0f) << "radius " << radius;
    EXPECT_EQ(ao.at(ao.width / 2, ao.height - 1), 1.0f);  // sky at the top
    for (float value : ao.pixels) ASSERT_FALSE(std::isnan(value)) << "radius " << radius;
  }
}

TEST(UE4, SetOverridesReachTheShader) {
  auto dark = make_run(ue4_pipeline("box", kBoxView, kCreaseRadius));
  auto none = make_run(ue4_pipeline("box", kBoxView, kCreaseRadius), {"ao.intensity=0"});
  dark->render(1);
  none->render(1);
  EXPECT_LT(channel_stats(dark->read("ao", "ao")).min, 0.8f);
  EXPECT_EQ(channel_stats(none->read("ao", "ao")).min, 1.0f);  // intensity 0 turns the occlusion off
}

TEST(UE4, SamplesAreRoundedToWholePairsOfSteps) {
  // samples = 2 * pairs * steps taps, rounded down: 9 runs as 8 (2 pairs of 2 steps); 16 runs
  // 4 pairs, a different image; steps = 4 at 16 samples is 2 pairs of 4 steps, different again.
  auto render = [](const std::vector<std::string>& overrides) {
    auto run = make_run(ue4_pipeline("box", kBoxView, kCreaseRadius), overrides);
    run->render(1);
    return run->read("ao", "ao");
  };
  const Image eight = render({"ao.samples=8"});
  const Image nine = render({"ao.samples=9"});
  const Image sixteen = render({"ao.samples=16"});
  const Image sixteen_long = render({"ao.samples=16", "ao.steps=4"});
  EXPECT_EQ(eight.pixels, nine.pixels);
  EXPECT_NE(eight.pixels, sixteen.pixels);
  EXPECT_NE(sixteen.pixels, sixteen_long.pixels);
}

TEST(UE4, MoreRadiusDarkensTheCreaseNeighbourhood) {
  // The study's radii. Floor points 0.15 m and 0.4 m in front of the face: each is clear while the
  // radius is shorter than its distance to the box and darkens as the radius grows past it. (Past
  // about 1.1 m the 1 m box is wholly inside the radius and the horizon stops rising.)
  const glm::vec3 points[] = {{0.0f, 0.0f, 0.65f}, {0.0f, 0.0f, 0.9f}};
  float previous[] = {2.0f, 2.0f};
  for (const char* radius : {"0.05", "0.25", "0.5", "1"}) {
    auto run = make_run(ue4_pipeline("box", kBoxView), {std::string("ao.radius=") + radius});
    run->render(1);
    const Image ao = run->read("ao", "ao");
    for (int i = 0; i < 2; ++i) {
      const float value = neighbourhood_mean(ao, project(*run, points[i]), 1);
      if (std::string(radius) == "0.05" || (i == 1 && std::string(radius) == "0.25")) {
        EXPECT_GT(value, 0.95f) << "point " << i << ", radius " << radius;
        EXPECT_LE(value, previous[i]) << "point " << i << ", radius " << radius;
      } else {
        EXPECT_LT(value, previous[i]) << "point " << i << ", radius " << radius;
      }
      previous[i] = value;
    }
  }
  EXPECT_LT(previous[0], 0.8f);
  EXPECT_LT(previous[1], 0.9f);
}

TEST(UE4, MoreIntensityAndPowerDarkenTheCrease) {
  for (const char* parameter : {"intensity", "power"}) {
    float previous = 2.0f;
    for (const char* value : {"0.5", "1", "2", "4"}) {
      auto run = make_run(ue4_pipeline("box", kBoxView, kCreaseRadius), {std::string("ao.") + parameter + "=" + value});
      run->render(1);
      const Image ao = run->read("ao", "ao");
      const float crease = ao.at(project(*run, {0.0f, 0.02f, 0.53f}).x, project(*run, {0.0f, 0.02f, 0.53f}).y);
      EXPECT_LT(crease, previous) << parameter << " " << value;
      previous = crease;
    }
  }
}

Texture pass_output(const PipelineRun& run, const std::string& pass, const std::string& slot) {
  for (const Renderer::Output& output : run.renderer().outputs())
    if (output.pass == pass && output.slot == slot) return output.texture;
  ADD_FAILURE() << "no output " << pass << "." << slot;
  return {};
}

TEST(UE4, RunsAsAChildAtOtherSizesThanItsInputs) {
  // A wrapper (MSSAO) runs the base through Host::create_child with inputs and output of any size.
  // Half-size output from full-size inputs: the shader maps the fragment into the inputs and
  // scales the radius to their pixels, so the crease and the open floor read as at full size.
  auto full = make_run(ue4_pipeline("box", kBoxView, kCreaseRadius));
  full->render(1);
  Host& host = full->renderer();
  ParamValues params = ParamValues::defaults(*plugins().find("ue4"));
  params.values[params.index_of("radius")] = {0.5};
  auto ue4 = host.create_child("ue4", params);
  const std::vector<NamedTexture> geometry{{"depth", pass_output(*full, "gbuffer", "depth")},
                                           {"normal", pass_output(*full, "gbuffer", "normal")}};
  const Texture half = host.acquire(Format::R16F, 48, 32);
  ue4->execute(full->renderer().camera(), geometry, std::vector<NamedTexture>{{"ao", half}});
  const Image ao = read_texture(half);
  host.release(half);
  ASSERT_EQ(ao.width, 48);
  // Half-size pixel coordinates of the full-size projections.
  const glm::ivec2 crease = project(*full, {0.0f, 0.02f, 0.53f}) / 2;
  const glm::ivec2 open_floor = project(*full, {0.0f, 0.0f, 2.2f}) / 2;
  EXPECT_LT(ao.at(crease.x, crease.y), 0.8f);
  EXPECT_GT(ao.at(open_floor.x, open_floor.y), 0.95f);
  const Stats stats = channel_stats(ao);
  EXPECT_GE(stats.min, 0.0f);
  EXPECT_LE(stats.max, 1.0f);
}

}  // namespace
}  // namespace aolab::test
