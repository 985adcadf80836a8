// What the host sets for common/foveation.glsl on every draw: a pass's foveation, or none.
#pragma once

#include "pipeline/foveation.hpp"
#include "pipeline/guard_band.hpp"

#include <aolab/host.hpp>

#include <array>

namespace aolab {

// u_fovea_pixel_ray (vec4): a target pixel p's view ray is (p * xy + zw, -1), through `camera`'s
// projection; u_fovea_direction (vec3): the unit ray through the centre, which lies at
// `foveation.center` of the `visible` rectangle; u_foveation (vec3): the inner and outer angles in
// radians and min_fraction. Without a foveation every pixel keeps every tap.
std::array<Uniform, 3> foveation_uniforms(const Foveation* foveation, const Camera& camera, int target_width,
                                          int target_height, const PixelRectangle& visible);

}  // namespace aolab
