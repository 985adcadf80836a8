// The screen-space limit: the reference's rays against the depth buffer as a height field. Where
// every occluder is on screen it is the full reference (and the closed form); where one is off
// screen it is brighter; an open plane is exactly unoccluded; a finite thickness only opens rays.
#include "closed_forms.hpp"
#include "reference_profile.hpp"
#include "test_pipelines.hpp"

namespace aolab::test {
namespace {

ReferenceSettings screen_space(int rays, float radius, float thickness = std::numeric_limits<float>::infinity()) {
  return {rays, radius, Falloff::None, Occluders::ScreenSpace, thickness};
}

// The corner's front view sees the wall up to ~2.3 m and across +-2.5 m, so every ray of length
// 0.5 m from a floor point within 0.5 m of the centre line ends on screen.

std::vector<TracedPixel> near_centre_line(std::vector<TracedPixel> pixels) {
  std::erase_if(pixels, [](const TracedPixel& pixel) { return std::abs(pixel.world.x) > 0.5f; });
  return pixels;
}

TEST(ScreenSpaceLimit, MatchesTheCornerClosedFormWhereTheWallIsOnScreen) {
  const float radius = 0.5f;
  const int rays = 256;
  auto run = rendered("corner", kCornerFront, 128, 96);
  expect_profile(near_centre_line(trace(*run, screen_space(rays, radius))), rays, 0.05, 2e-3,
                 [](glm::vec3 p) { return static_cast<double>(p.z); },
                 [&](double d) { return corner_visibility(d, radius); }, 500);
}

TEST(ScreenSpaceLimit, TracesTheReferencesOwnRaysWhereTheWallIsOnScreen) {
  auto run = rendered("corner", kCornerFront, 128, 96);
  const auto full = near_centre_line(trace(*run, {128, 0.5f, Falloff::None}));
  const auto limit = near_centre_line(trace(*run, screen_space(128, 0.5f)));
  ASSERT_EQ(full.size(), limit.size());
  double difference = 0;
  for (std::size_t i = 0; i < full.size(); ++i) difference += std::abs(full[i].visibility - limit[i].visibility);
  // The same rays, blocked alike but for the few whose hit lies within a march step of R.
  EXPECT_LT(difference / static_cast<double>(full.size()), 2e-3);
}

// Looking down at the floor just in front of the wall, with the wall above the top of the image:
// the floor is all a screen-space method sees, so the limit is exactly 1 where the wall occludes.
TEST(ScreenSpaceLimit, IsBrighterWhereTheOccluderIsOffScreen) {
  const float radius = 1.0f;
  auto run = rendered("corner", "{eye: [0, 3, 2.5], target: [0, 0, 1.5], fov_y_deg: 30}");
  const auto full = trace(*run, {64, radius, Falloff::None});
  const auto limit = trace(*run, screen_space(64, radius));
  ASSERT_EQ(full.size(), limit.size());
  double full_sum = 0;
  int near_wall = 0;
  for (std::size_t i = 0; i < full.size(); ++i) {
    ASSERT_EQ(limit[i].visibility, 1.0);
    if (full[i].world.z > 0.8f * radius) continue;
    full_sum += full[i].visibility, ++near_wall;
  }
  ASSERT_GT(near_wall, 300);
  EXPECT_LT(full_sum / near_wall, 0.97);
}

TEST(ScreenSpaceLimit, SeesAnOpenPlaneExactlyUnoccluded) {
  auto run = rendered("plane", "{eye: [0, 1.6, 0], target: [0, 0, -4], fov_y_deg: 60}");
  const auto pixels = trace(*run, screen_space(64, 5.0f));
  ASSERT_GT(pixels.size(), 2000u);
  for (const TracedPixel& pixel : pixels) ASSERT_EQ(pixel.visibility, 1.0);
}

// A convex surface never occludes itself. The sphere is tessellated, and at every edge between
// two facets a pixel's plane extended over its square juts out in front of the next facet: a point
// there must be behind the neighbour's plane too, else grazing rays are blocked by those steps
// (more of them the finer the march, so the march did not converge). Points on the upper half of
// the sphere are out of reach of the floor. Mean occlusion 0.0012 here, 0.0022 without the
// neighbours' planes; the rest is near the rim, where the planes are seen edge-on.
TEST(ScreenSpaceLimit, SeesAConvexSurfaceUnoccluded) {
  auto run = rendered("sphere_on_plane", "{eye: [0, 3, 3], target: [0, 1, 0], fov_y_deg: 40}", 128, 96);
  ReferenceSettings fine = screen_space(64, 0.25f);
  fine.march_step_px = 0.25f;
  double occlusion = 0;
  int upper = 0;
  for (const TracedPixel& pixel : trace(*run, fine)) {
    if (pixel.world.y < 1.05f) continue;
    occlusion += 1.0 - pixel.visibility, ++upper;
  }
  ASSERT_GT(upper, 1500);
  EXPECT_LT(occlusion / upper, 1.6e-3);
}

// A finite thickness blocks a subset of what an infinite one blocks, and opens the rays that
// pass far behind the box's silhouette.
TEST(ScreenSpaceLimit, AFiniteThicknessOnlyOpensRays) {
  auto run = rendered("box", kBoxCorner);
  const auto infinite = trace(*run, screen_space(32, 1.0f));
  const auto thin = trace(*run, screen_space(32, 1.0f, 0.05f));
  ASSERT_EQ(infinite.size(), thin.size());
  double opened = 0;
  for (std::size_t i = 0; i < infinite.size(); ++i) {
    ASSERT_GE(thin[i].visibility, infinite[i].visibility);
    opened += thin[i].visibility - infinite[i].visibility;
  }
  EXPECT_GT(opened / static_cast<double>(infinite.size()), 0.005);
}

TEST(ScreenSpaceLimit, IsCachedApartFromTheReferenceAndByThickness) {
  const auto cache = temp_dir();
  auto run = rendered("box", kBoxCorner);
  const RunReference full = reference_for_run(*run, {16, 1.0f, Falloff::None}, cache);
  const RunReference limit = reference_for_run(*run, screen_space(16, 1.0f), cache);
  EXPECT_FALSE(limit.from_cache);
  EXPECT_NE(full.cache_file, limit.cache_file);
  EXPECT_TRUE(reference_for_run(*run, screen_space(16, 1.0f), cache).from_cache);
  EXPECT_FALSE(reference_for_run(*run, screen_space(16, 1.0f, 0.2f), cache).from_cache);
}

}  // namespace
}  // namespace aolab::test
