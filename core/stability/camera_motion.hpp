// The camera moves of the stability measures: sub-pixel jitter and a small orbit.
#pragma once

#include "scene/camera.hpp"

#include <glm/vec2.hpp>

namespace aolab {

// The radical inverse of `index` in `base`: 1 -> 1/2, 2 -> 1/4, 3 -> 3/4 in base 2.
double halton(int index, int base);

// Frame `frame`'s sub-pixel offset: Halton(2, 3) point frame + 1, centred on 0, so each side in
// [-0.5, 0.5) px.
glm::vec2 jitter_offset(int frame);

// `camera` turned by `degrees` about the vertical axis through its target: the eye moves on a
// horizontal circle, still looking at the target.
CameraConfig orbited(const CameraConfig& camera, float degrees);

}  // namespace aolab
