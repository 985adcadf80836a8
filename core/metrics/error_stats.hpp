// The statistics of one set of pixels: the whole image's geometry or one region of it.
#pragma once

#include "metrics/error_metrics.hpp"

#include <cmath>
#include <vector>

namespace aolab {

// A non-finite estimate on a geometry pixel is the technique's failure, not missing data: every
// statistic reads it as reference - 1, an error of exactly -1.
inline double usable_estimate(float reference, float estimate) {
  return std::isfinite(estimate) ? estimate : static_cast<double>(reference) - 1.0;
}

// Over the pixels where `mask` is nonzero; `ssim_map` is masked_ssim_map of the same images.
ErrorStats error_stats(const Image& reference, const Image& estimate, const std::vector<double>& ssim_map,
                       const Image& mask);

}  // namespace aolab
