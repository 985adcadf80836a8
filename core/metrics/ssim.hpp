// SSIM (Wang et al. 2004) restricted to geometry pixels.
#pragma once

#include "image/image.hpp"

#include <vector>

namespace aolab {

// Per pixel SSIM of `estimate` against `reference`, 11x11 Gaussian window (sigma 1.5),
// C1 = (0.01 L)^2, C2 = (0.03 L)^2, L = 1. Each window's means, variances and covariance read only
// the pixels where `mask` is nonzero (and inside the image), with the Gaussian weights renormalised
// over them, so sky never blurs into a geometry pixel's statistics. Values where `mask` is zero are 0.
std::vector<double> masked_ssim_map(const Image& reference, const Image& estimate, const Image& mask);

}  // namespace aolab
