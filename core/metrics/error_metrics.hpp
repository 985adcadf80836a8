// How far an AO image is from a reference, over the pixels that show geometry: the numbers aolab
// reports as a technique's accuracy. Every statistic is computed on float data.
#pragma once

#include "image/image.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace aolab {

// Pixels without geometry (sky) carry this value in a reference image; no metric ever reads them.
inline constexpr float kNoGeometry = -1.0f;

struct ErrorStats {
  std::size_t pixels = 0;  // geometry pixels the statistics cover
  double rmse = 0;
  double mae = 0;
  double bias = 0;         // mean of estimate - reference: > 0 means the estimate is too bright
  double p99_abs = 0;      // 99th percentile of |estimate - reference|
  double ssim = 1;         // mean SSIM, 11x11 Gaussian window (sigma 1.5), C1 = 0.01^2, C2 = 0.03^2
  double fit_gain = 1;     // least-squares reference ~ gain * estimate + offset
  double fit_offset = 0;
  double fitted_rmse = 0;  // RMSE of gain * estimate + offset against the reference
  std::size_t nonfinite = 0;  // estimates that were NaN or infinite, each counted as an error of -1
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
