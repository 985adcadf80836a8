// The stability measures on synthetic inputs whose answers are known: flicker of static and noisy
// sequences, reprojection under a pure camera rotation, the banding spectrum, and the camera moves.
#include "reference/pixel_geometry.hpp"
#include "scene/camera.hpp"
#include "stability/banding.hpp"
#include "stability/camera_motion.hpp"
#include "stability/flicker.hpp"
#include "stability/reprojection.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace aolab {
namespace {

constexpr int kWidth = 64, kHeight = 36;

Image filled(float value, int width = kWidth, int height = kHeight) {
  return {width, height, 1, std::vector<float>(static_cast<std::size_t>(width) * height, value)};
}

// `frames` images of `base` plus independent Gaussian noise of standard deviation `sigma`.
std::vector<Image> noisy_frames(const Image& base, int frames, double sigma, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(sigma));
  std::vector<Image> sequence(static_cast<std::size_t>(frames), base);
  for (Image& frame : sequence)
    for (float& value : frame.pixels) value += noise(generator);
  return sequence;
}

TEST(StabilityFlicker, AStaticSequenceHasNone) {
  const std::vector<Image> still(8, filled(0.7f));
  const Flicker flicker = jitter_flicker(still, still, filled(1.0f));
  EXPECT_EQ(flicker.flicker, 0.0);
  EXPECT_EQ(flicker.error_flicker, 0.0);
  EXPECT_EQ(flicker.calm_flicker, 0.0);
  EXPECT_EQ(flicker.pixels, static_cast<std::size_t>(kWidth * kHeight));
  EXPECT_EQ(flicker.calm_pixels, flicker.pixels);
}

TEST(StabilityFlicker, NoiseOfStdSGivesFlickerS) {
  const std::vector<Image> ao = noisy_frames(filled(0.6f), 64, 0.05, 1);
  const std::vector<Image> reference = noisy_frames(filled(0.6f), 64, 0.02, 2);
  const Flicker flicker = jitter_flicker(ao, reference, filled(1.0f));
  EXPECT_NEAR(flicker.flicker, 0.05, 0.05 * 0.02);
  EXPECT_NEAR(flicker.reference_flicker, 0.02, 0.02 * 0.02);
  EXPECT_NEAR(flicker.ratio, 2.5, 0.1);
  EXPECT_NEAR(flicker.error_flicker, std::hypot(0.05, 0.02), 0.002);  // independent noises add in quadrature
  EXPECT_EQ(flicker.calm_pixels, 0u);  // the reference's own flicker, 0.02, is never calm
}

TEST(StabilityFlicker, OnlyMaskedPixelsCount) {
  std::vector<Image> ao = noisy_frames(filled(0.5f), 16, 0.1, 3);
  Image mask = filled(0.0f);
  for (Image& frame : ao) frame.pixels[0] = 0.5f;  // steady where the mask is
  mask.pixels[0] = 1.0f;
  EXPECT_EQ(jitter_flicker(ao, ao, mask).flicker, 0.0);
}

TEST(StabilityFlicker, ChangesOfNoiseOfStdSGiveFlickerS) {
  const std::vector<Image> frames = noisy_frames(filled(0.5f), 33, 0.04, 4);
  ChangeFlicker flicker;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    Image change = frames[i];
    for (std::size_t p = 0; p < change.pixels.size(); ++p) change.pixels[p] -= frames[i - 1].pixels[p];
    flicker.add(change, filled(0.0f));
  }
  const Flicker result = flicker.result();
  EXPECT_NEAR(result.flicker, 0.04, 0.04 * 0.02);
  EXPECT_EQ(result.reference_flicker, 0.0);
  EXPECT_TRUE(std::isnan(result.ratio));  // no truth to compare with
  EXPECT_NEAR(result.calm_flicker, 0.04, 0.04 * 0.02);
  EXPECT_EQ(result.pixels, static_cast<std::size_t>(32 * kWidth * kHeight));
}

TEST(StabilityFlicker, SteadyPixelsKeepTheirDepthWithinTwoPercent) {
  std::vector<Image> depths(3, filled(10.0f));
  depths[1].pixels[0] = 10.1f;   // 1 %: the same surface
  depths[2].pixels[1] = 10.3f;   // 3 %: another
  depths[1].pixels[2] = 100.0f;  // sky in one frame
  const Image steady = steady_pixels(depths, 100.0f);
  EXPECT_EQ(steady.pixels[0], 1.0f);
  EXPECT_EQ(steady.pixels[1], 0.0f);
  EXPECT_EQ(steady.pixels[2], 0.0f);
  EXPECT_EQ(steady.pixels[3], 1.0f);
}

// Linear view depth of the floor y = 0 at every pixel of `camera`; the far plane where it is missed.
Image floor_depth(const Camera& camera) {
  const PixelGeometry geometry(camera, kWidth, kHeight);
  Image depth = filled(camera.far);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const glm::vec3 at_one = geometry.position(x, y, 1.0f);  // the point at view depth 1
      const float t = geometry.eye().y / (geometry.eye().y - at_one.y);
      if (t > 0 && t < camera.far) depth.at(x, y) = t;
    }
  return depth;
}

// A value that depends on the surface point only: what a perfectly stable technique would give.
Image surface_value(const Camera& camera, const Image& depth) {
  const PixelGeometry geometry(camera, kWidth, kHeight);
  Image value = filled(0.0f);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const glm::vec3 p = geometry.position(x, y, depth.at(x, y));
      value.at(x, y) = 0.5f + 0.02f * p.x + 0.01f * p.z;
    }
  return value;
}

TEST(StabilityReprojection, APureRotationOverAPlaneChangesNothing) {
  CameraConfig pose;
  pose.eye = {0, 1.6f, 0};
  pose.target = {0, 0, -4};
  const Camera before = make_camera(pose, kWidth, kHeight);
  pose.target = {0.3f, 0.1f, -4};  // about 4 degrees of yaw and 1.4 of pitch: several pixels
  const Camera after = make_camera(pose, kWidth, kHeight);
  const Image before_depth = floor_depth(before), after_depth = floor_depth(after);
  const Image change = reprojected_change(surface_value(after, after_depth), {after_depth, after},
                                          surface_value(before, before_depth), {before_depth, before});
  const Image unmoved = surface_value(before, before_depth), moved = surface_value(after, after_depth);
  int compared = 0;
  double change_sum = 0, same_pixel_sum = 0;
  for (std::size_t i = 0; i < change.pixels.size(); ++i)
    if (std::isfinite(change.pixels[i])) {
      ++compared;
      change_sum += std::abs(change.pixels[i]);
      same_pixel_sum += std::abs(moved.pixels[i] - unmoved.pixels[i]);
    }
  EXPECT_GT(compared, kWidth * kHeight / 3);  // the floor, less what the turn brought into view
  // Bilinear reads of a value linear on the floor are exact but for perspective: far, wide pixels.
  EXPECT_LT(change_sum / compared, 2e-4);
  EXPECT_GT(same_pixel_sum, 20 * change_sum);  // the same pixel shows another point
}

TEST(StabilityReprojection, AChangedValueIsSeenAndSkyIsLeftOut) {
  CameraConfig pose;
  pose.eye = {0, 1.6f, 0};
  pose.target = {0, 0, -4};
  const Camera camera = make_camera(pose, kWidth, kHeight);
  const Image depth = floor_depth(camera);
  Image brighter = surface_value(camera, depth);
  for (float& value : brighter.pixels) value += 0.1f;
  const Image change = reprojected_change(brighter, {depth, camera}, surface_value(camera, depth), {depth, camera});
  EXPECT_NEAR(change.at(kWidth / 2, 2), 0.1f, 1e-5f);          // floor, near the bottom
  EXPECT_TRUE(std::isnan(change.at(kWidth / 2, kHeight - 1)));  // sky
}

Image rows_of(const std::function<float(int x, int y)>& value, int height = 64) {
  Image image = filled(0.0f, kWidth, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < kWidth; ++x) image.at(x, y) = value(x, y);
  return image;
}

TEST(StabilityBanding, FindsStripesOfAKnownPeriodAndAmplitude) {
  const float amplitude = 0.03f;
  const Image striped = rows_of([&](int x, int y) {
    return 0.8f - 0.002f * y + 0.001f * x + amplitude * std::sin(2 * glm::pi<float>() * y / 8.0f);
  });
  const Banding banding = row_banding(striped, filled(1.0f, kWidth, 64));
  EXPECT_EQ(banding.rows, 64);
  EXPECT_NEAR(banding.peak_amplitude, amplitude, 1e-3);  // less what the line through the means takes
  EXPECT_EQ(banding.peak_period_rows, 8.0);
}

TEST(StabilityBanding, FindsNothingInASmoothGradient) {
  const Image gradient = rows_of([](int x, int y) { return 0.3f + 0.006f * y + 0.002f * x; });
  EXPECT_LT(row_banding(gradient, filled(1.0f, kWidth, 64)).peak_amplitude, 1e-5);
}

TEST(StabilityBanding, MeasuresTheLongestRunOfMaskedRows) {
  Image mask = filled(1.0f, kWidth, 64);
  for (int x = 0; x < kWidth; ++x) mask.at(x, 40) = 0.0f;  // a row without pixels splits the rows 40 / 23
  const Banding banding = row_banding(rows_of([](int, int y) { return 0.01f * static_cast<float>(y % 2); }), mask);
  EXPECT_EQ(banding.rows, 40);
}

TEST(StabilityCamera, HaltonJitterAndOrbit) {
  EXPECT_EQ(halton(1, 2), 0.5);
  EXPECT_EQ(halton(3, 2), 0.75);
  EXPECT_DOUBLE_EQ(halton(5, 3), 7.0 / 9.0);
  EXPECT_EQ(jitter_offset(0).x, 0.0f);
  EXPECT_FLOAT_EQ(jitter_offset(0).y, 1.0f / 3.0f - 0.5f);
  CameraConfig pose;
  pose.eye = {0, 2, 5};
  pose.target = {0, 1, 0};
  const CameraConfig turned = orbited(pose, 90);
  EXPECT_NEAR(turned.eye.x, 5, 1e-5);
  EXPECT_NEAR(turned.eye.y, 2, 1e-6);
  EXPECT_NEAR(turned.eye.z, 0, 1e-5);
  EXPECT_EQ(turned.target, pose.target);
}

}  // namespace
}  // namespace aolab
