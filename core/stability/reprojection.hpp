// The change of a value at the same surface point between two frames of a moving camera: each
// pixel of the current frame is unprojected through its depth and the current camera, projected
// into the previous camera, and the previous frame read there (bilinearly).
#pragma once

#include "image/image.hpp"

#include <aolab/host.hpp>

namespace aolab {

struct CameraFrame {
  const Image& depth;  // linear view depth, the far plane on sky
  const Camera& camera;
};

// Per pixel: current - previous at the same point; NaN on sky, where the point leaves the previous
// frame, or where the previous depth there is more than `tolerance` (relative) from the point's
// depth in the previous camera (the point was hidden, or lies across a depth jump).
Image reprojected_change(const Image& current, const CameraFrame& current_frame, const Image& previous,
                         const CameraFrame& previous_frame, float tolerance = 0.01f);

}  // namespace aolab
