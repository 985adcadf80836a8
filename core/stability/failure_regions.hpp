// The pixel sets the failure cases are measured over: 1-channel masks, 1 inside, from linear view
// depth (the far plane on sky).
#pragma once

#include "image/image.hpp"

#include <aolab/host.hpp>

namespace aolab {

// Background behind a depth jump, where halos appear: geometry pixels with a pixel within
// `band_px` (Chebyshev distance) that is geometry and nearer by more than `depth_jump` of their depth.
Image far_side_band(const Image& depth, const Camera& camera, int band_px = 4, float depth_jump = 0.1f);

// Thin parts: geometry pixels with, within `width_px` to the left and within `width_px` to the
// right on their row, a pixel farther by more than `depth_jump` of their depth, or sky.
Image thin_parts(const Image& depth, const Camera& camera, int width_px = 6, float depth_jump = 0.1f);

// Behind thin occluders: geometry pixels that are no thin part and have, within `reach` (a fraction
// of the image width) to the left and within it to the right on their row, a thin part nearer by
// more than `depth_jump` of their depth: the background between poles or slats.
Image behind_thin_parts(const Image& depth, const Camera& camera, float reach = 0.125f, float depth_jump = 0.1f);

}  // namespace aolab
