// The pixel sets the metrics are reported over besides the whole image: 1-channel masks (1 inside,
// 0 outside), each a subset of `geometry`.
#pragma once

#include "image/image.hpp"

namespace aolab {

// Geometry pixels within `band_px` (Chebyshev distance) of a depth discontinuity: a geometry pixel
// whose 4-neighbour is not geometry, or whose depth differs from its 4-neighbour's by more than
// `depth_jump` times the nearer of the two depths.
Image silhouette_band(const Image& geometry, const Image& depth, int band_px, float depth_jump);

// Geometry pixels in the outer round(fraction * width) columns or round(fraction * height) rows.
Image border_band(const Image& geometry, float fraction);

// Geometry pixels whose reference visibility is exactly 1.
Image open_floor(const Image& geometry, const Image& reference);

}  // namespace aolab
