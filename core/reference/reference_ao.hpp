// Ray-traced ground truth for exactly the pixels a G-buffer produced: each pixel's point is its
// rasterized depth unprojected at the pixel centre, its normal the hit triangle's geometric normal;
// N cosine-weighted rays of length R go out from just above the surface, against the scene's
// triangles (the full reference) or against the depth buffer taken as a height field (the
// screen-space limit: what a perfect screen-space method would output, of one depth layer or two).
#pragma once

#include "image/image.hpp"
#include "reference/row_scheduler.hpp"
#include "scene/scene.hpp"

#include <aolab/host.hpp>

#include <limits>
#include <string>
#include <string_view>

namespace aolab {

// What a ray that hits at distance t < R takes away from visibility. None: binary occlusion (the
// unoccluded fraction); the others are obscurance, 1 - rho(t / R) per ray.
enum class Falloff {
  None,       // rho = 1: ambient occlusion
  Linear,     // rho = 1 - x
  Quadratic,  // rho = 1 - x^2 (SAO's recommended variant)
  Smooth,     // rho = (1 - x^2)^3 (SAO's HPG 2012 demo)
};
std::string_view falloff_name(Falloff falloff);
Falloff parse_falloff(std::string_view name);  // throws std::invalid_argument listing the names
float falloff_weight(Falloff falloff, float x);  // rho(x), x = t / R in [0, 1]

// What the rays are traced against.
enum class Occluders {
  Scene,        // every triangle, on screen or not: the full reference
  ScreenSpace,  // the depth buffer as a height field: the screen-space limit
};

// The screen-space limit's march: one depth-buffer lookup per this many pixels along the ray's
// projection. Its discretisation error is measured in docs/ground-truth.md (not yet converged).
inline constexpr float kDefaultMarchStepPx = 0.5f;

// The G-buffer's min_separation default, for a pipeline whose G-buffer declares none.
inline constexpr float kDefaultMinSeparation = 0.3f;

constexpr int kMaxReferenceRays = 1 << 20;  // per pixel; more would allocate gigabytes of directions

struct ReferenceSettings {
  int rays = 256;
  float radius = 1.0f;  // metres
  Falloff falloff = Falloff::None;
  Occluders occluders = Occluders::Scene;
  // ScreenSpace only: a ray is blocked where it passes behind the depth surface by less than
  // this (metres of view depth); infinity: anything behind the surface blocks.
  float thickness = std::numeric_limits<float>::infinity();
  float march_step_px = kDefaultMarchStepPx;  // ScreenSpace only
  // ScreenSpace only: the depth layers traced, 1 (the depth buffer) or 2 (with the G-buffer's
  // depth2, the nearest surface at least min_separation metres of view depth behind the first).
  int layers = 1;
  float min_separation = kDefaultMinSeparation;  // with 2 layers
};

struct TracedReference {
  Image visibility;
  double bvh_build_seconds = 0;  // of the tracing's time, what building the scene's BVH took
};

// Visibility per pixel of `depth` (linear view depth, as the G-buffer writes it; >= camera.far
// is sky), kNoGeometry on sky. `progress` may cancel by throwing (see trace_rows). Deterministic: the same inputs give the same bytes, whatever the
// thread count. Uses every core.
TracedReference trace_reference(const Scene& scene, const Camera& camera, const Image& depth,
                                const ReferenceSettings& settings, const ReferenceProgress& progress = {});

}  // namespace aolab
