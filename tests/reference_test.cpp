// The ray-traced reference proven against closed forms, and its bookkeeping: sky, determinism, cache.
#include "closed_forms.hpp"
#include "reference_profile.hpp"
#include "test_pipelines.hpp"

#include <numbers>

namespace aolab::test {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Reference, MatchesTheCornerClosedFormAcrossTheFloor) {
  const float radius = 1.5f;
  const int rays = 256;
  auto run = rendered("corner", kCornerView, 128, 96);
  expect_profile(trace(*run, {rays, radius, Falloff::None}), rays, 0.05, 2e-3,
                 [](glm::vec3 p) { return static_cast<double>(p.z); },
                 [&](double d) { return corner_visibility(d, radius); });
}

// Obscurance sees each wall hit at t = d / x, x the disk coordinate toward the wall:
// 1 - (1/pi) * integral over x in [a, 1] of 2 sqrt(1 - x^2) rho(a / x).
double corner_obscurance(double d, double radius, const std::function<double(double)>& rho) {
  const double a = d / radius;
  if (a >= 1) return 1;
  const int steps = 4000;
  double integral = 0;
  for (int i = 0; i < steps; ++i) {
    const double x = a + (1 - a) * (i + 0.5) / steps;
    integral += 2 * std::sqrt(1 - x * x) * rho(a / x);
  }
  return 1 - integral * (1 - a) / steps / kPi;
}

TEST(Reference, MatchesTheCornerClosedFormForEachFalloff) {
  const float radius = 1.5f;
  const int rays = 128;
  auto run = rendered("corner", kCornerView);
  const std::pair<Falloff, std::function<double(double)>> falloffs[] = {
      {Falloff::Linear, [](double x) { return 1 - x; }},
      {Falloff::Quadratic, [](double x) { return 1 - x * x; }},
      {Falloff::Smooth, [](double x) { return std::pow(1 - x * x, 3); }},
  };
  for (const auto& [falloff, rho] : falloffs) {
    SCOPED_TRACE(std::string(falloff_name(falloff)));
    // A weighted hit varies less than a binary one, so the binary error bounds it.
    expect_profile(trace(*run, {rays, radius, falloff}), rays, 0.05, 2e-3,
                   [](glm::vec3 p) { return static_cast<double>(p.z); },
                   [&, &rho = rho](double d) { return corner_obscurance(d, radius, rho); });  // clang 14: no binding captures
  }
}

// A unit sphere resting on the floor, seen from a floor point at distance x from the contact
// point: form factor r^3 / (x^2 + r^2)^(3/2) when R reaches past the whole sphere.
TEST(Reference, MatchesTheSphereOnPlaneClosedForm) {
  const int rays = 256;
  auto run = rendered("sphere_on_plane", kSphereView, 128, 96);
  // The 48 x 96 tessellation is inscribed in the sphere: it subtends up to ~0.3 % less.
  expect_profile(trace(*run, {rays, 50.0f, Falloff::None}), rays, 0.1, 3e-3,
                 [](glm::vec3 p) { return std::hypot(static_cast<double>(p.x), static_cast<double>(p.z)); },
                 sphere_on_plane_visibility);
}

TEST(Reference, SeesAnOpenPlaneExactlyUnoccluded) {
  auto run = rendered("plane", "{eye: [0, 1.6, 0], target: [0, 0, -4], fov_y_deg: 60}");
  const auto pixels = trace(*run, {64, 5.0f, Falloff::None});
  ASSERT_GT(pixels.size(), 2000u);
  for (const TracedPixel& pixel : pixels) ASSERT_EQ(pixel.visibility, 1.0);
}

TEST(Reference, MarksSkyAndKeepsGeometryInTheUnitInterval) {
  auto run = rendered("default", kWithSky);
  const RunReference reference = reference_for_run(*run, {32, 1.0f, Falloff::None}, {});
  const float far = run->renderer().camera().far;
  int sky = 0;
  for (std::size_t i = 0; i < reference.visibility.pixels.size(); ++i) {
    const float value = reference.visibility.pixels[i];
    const bool no_geometry = reference.depth.pixels[i] >= far;
    sky += no_geometry;
    if (no_geometry) EXPECT_EQ(value, kNoGeometry);
    else EXPECT_TRUE(value >= 0 && value <= 1) << value;
  }
  EXPECT_GT(sky, 500);
}

TEST(Reference, GivesTheSameBytesEveryRun) {
  auto run = rendered("box", kBoxCorner);
  const ReferenceSettings settings{48, 1.0f, Falloff::None};
  EXPECT_EQ(reference_for_run(*run, settings, {}).visibility.pixels,
            reference_for_run(*run, settings, {}).visibility.pixels);
}

TEST(Reference, CachesByWhatDeterminesIt) {
  const auto cache = temp_dir();
  auto run = rendered("box", kBoxCorner);
  const ReferenceSettings settings{16, 1.0f, Falloff::None};
  const RunReference first = reference_for_run(*run, settings, cache);
  const RunReference second = reference_for_run(*run, settings, cache);
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(first.cache_file, second.cache_file);
  EXPECT_EQ(first.visibility.pixels, second.visibility.pixels);
  for (const ReferenceSettings& other : {ReferenceSettings{17, 1.0f, Falloff::None}, ReferenceSettings{16, 1.1f, Falloff::None},
                                         ReferenceSettings{16, 1.0f, Falloff::Linear}})
    EXPECT_FALSE(reference_for_run(*run, other, cache).from_cache);
  auto moved = rendered("box", "{eye: [2.5, 1.9, 3], target: [0, 0.4, 0], fov_y_deg: 50}");
  EXPECT_FALSE(reference_for_run(*moved, settings, cache).from_cache);
}

TEST(Reference, RadiusDefaultsToTheAoPassAndItsBase) {
  auto direct = make_run(
      "output: {width: 32, height: 32}\ncamera: {eye: [0, 2, 4], target: [0, 0, 0], fov_y_deg: 60}\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n"
      "  - {name: ao, plugin: sao, params: {radius: 2.5}, inputs: {depth: gbuffer.depth}}\n");
  EXPECT_EQ(ao_radius(direct->config()), 2.5f);
  auto wrapped = make_run(
      "output: {width: 32, height: 32}\ncamera: {eye: [0, 2, 4], target: [0, 0, 0], fov_y_deg: 60}\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n"
      "  - {name: ao, plugin: mssao, base: {plugin: sao, params: {radius: 0.75}}, inputs: {depth: gbuffer.depth}}\n");
  EXPECT_EQ(ao_radius(wrapped->config()), 0.75f);
}

}  // namespace
}  // namespace aolab::test
