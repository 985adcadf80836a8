// How far an AO image is from a reference, over the pixels that show geometry: the numbers aolab
// reports as a technique's accuracy. Every statistic is computed on float data.
#pragma once

#include "image/image.hpp"
#include "metrics/metric.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace aolab {

// Pixels without geometry (sky) carry this value in a reference image; no metric ever reads them.
inline constexpr float kNoGeometry = -1.0f;

// One value per declared metric (metrics.hpp), in the order of metrics(): stats[kRmse].
struct ErrorStats {
  ErrorStats();  // no pixels: every metric at its empty value
  std::size_t pixels = 0;  // geometry pixels the statistics cover
  std::vector<double> values;
  double operator[](std::size_t metric) const { return values[metric]; }
};

struct RegionStats {
  std::string region;  // "silhouette", "border", "open_floor"
  ErrorStats stats;
};

struct AoComparison {
  ErrorStats all;
  std::vector<RegionStats> regions;
};

struct CompareOptions {
  int silhouette_band_px = 2;       // pixels within this many of a depth discontinuity
  float depth_jump = 0.1f;          // relative depth step between neighbours that is a discontinuity
  float border_fraction = 0.05f;    // the outer 5 % of the width and of the height
};

// 1 where `reference` shows geometry (a finite value >= 0), 0 on sky.
Image geometry_mask(const Image& reference);

// `reference` and `estimate`: 1-channel visibility of one size. `geometry`: nonzero where pixels
// count; a pixel the reference marks as sky never counts, whatever `geometry` says. `depth`
// (linear view depth, may be null) finds the silhouette band; without it that region is left out.
// A region without pixels is still listed, with pixels 0 and default statistics.
// Throws std::invalid_argument on mismatched sizes or channel counts.
AoComparison compare_ao(const Image& reference, const Image& estimate, const Image& geometry, const Image* depth,
                        const CompareOptions& options = {});

}  // namespace aolab
