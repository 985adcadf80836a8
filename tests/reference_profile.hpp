// Checks shared by the tests of the reference and of the screen-space limit: a traced image's
// floor pixels compared with a closed form, pixel by pixel and in bins, within bounds taken from
// the Monte Carlo standard error.
#pragma once

#include "test_support.hpp"

#include "metrics/error_metrics.hpp"
#include "reference/run_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

namespace aolab::test {

inline std::unique_ptr<PipelineRun> rendered(const std::string& scene, const std::string& camera, int width = 96,
                                             int height = 72) {
  auto run = make_run("output: {width: " + std::to_string(width) + ", height: " + std::to_string(height) +
                      "}\nscene: " + scene + "\ncamera: " + camera +
                      "\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n"
                      "  - {name: ao, plugin: sao, params: {radius: 1}, inputs: {depth: gbuffer.depth}}\n");
  run->render(1);
  return run;
}

struct TracedPixel {
  glm::vec3 world;
  double visibility;
};

// Every geometry pixel of a traced image of `run`, with the world point it stands for.
inline std::vector<TracedPixel> traced_pixels(const PipelineRun& run, const RunReference& reference) {
  std::vector<TracedPixel> pixels;
  for (int y = 0; y < reference.depth.height; ++y)
    for (int x = 0; x < reference.depth.width; ++x) {
      const float visibility = reference.visibility.at(x, y);
      if (visibility == kNoGeometry) continue;
      pixels.push_back({unproject(run, {x, y}, reference.depth.at(x, y)), visibility});
    }
  return pixels;
}

// A fresh (uncached) trace.
inline std::vector<TracedPixel> trace(const PipelineRun& run, const ReferenceSettings& settings) {
  return traced_pixels(run, reference_for_run(run, settings, {}));
}

// A binary estimate from N rays has standard error sqrt(p (1 - p) / N); a mean over K pixels of
// about the same p has that over sqrt(K). Stratified directions do better than independent ones,
// so 4 standard errors (plus what the tessellation or the surface offset explain) is a bound
// that fails only when the estimator is biased.
inline double standard_error(double p, double samples) { return std::sqrt(std::max(p * (1 - p), 1e-4) / samples); }

// Floor pixels binned by `coordinate`, comparing the mean visibility with the mean closed form.
inline void expect_profile(const std::vector<TracedPixel>& pixels, int rays, double bin_width, double model_tolerance,
                           const std::function<double(glm::vec3)>& coordinate,
                           const std::function<double(double)>& visibility, int min_floor_pixels = 1000) {
  struct Bin {
    double measured = 0, expected = 0;
    int pixels = 0;
  };
  std::map<int, Bin> bins;
  int floor_pixels = 0;
  for (const TracedPixel& pixel : pixels) {
    if (std::abs(pixel.world.y) > 1e-3f) continue;
    ++floor_pixels;
    const double at = coordinate(pixel.world);
    const double expected = visibility(at);
    EXPECT_NEAR(pixel.visibility, expected, 5 * standard_error(expected, rays) + model_tolerance) << "at " << at;
    Bin& bin = bins[static_cast<int>(at / bin_width)];
    bin.measured += pixel.visibility, bin.expected += expected, ++bin.pixels;
  }
  ASSERT_GT(floor_pixels, min_floor_pixels);
  for (const auto& [index, bin] : bins) {
    const double expected = bin.expected / bin.pixels;
    EXPECT_NEAR(bin.measured / bin.pixels, expected, 4 * standard_error(expected, rays * bin.pixels) + model_tolerance)
        << "bin at " << index * bin_width << " with " << bin.pixels << " pixels";
  }
}

}  // namespace aolab::test
