// Ray-traced ground truth for exactly the pixels a G-buffer produced: each pixel's point is its
// rasterized depth unprojected at the pixel centre, its normal the hit triangle's geometric normal;
// N cosine-weighted rays of length R go out from just above the surface against the same triangles.
#pragma once

#include "image/image.hpp"
#include "scene/scene.hpp"

#include <aolab/host.hpp>

#include <functional>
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

constexpr int kMaxReferenceRays = 1 << 20;  // per pixel; more would allocate gigabytes of directions

struct ReferenceSettings {
  int rays = 256;
  float radius = 1.0f;  // metres
  Falloff falloff = Falloff::None;
};

// Called now and then from the calling thread with the rows finished so far. If it throws, the
// trace stops and trace_reference rethrows that exception: the way to cancel a trace.
using ReferenceProgress = std::function<void(int rows_done, int rows_total)>;

// Visibility per pixel of `depth` (linear view depth, as the G-buffer writes it; >= camera.far
// is sky), kNoGeometry on sky. Deterministic: the same inputs give the same bytes, whatever the
// thread count. Uses every core.
Image trace_reference(const Scene& scene, const Camera& camera, const Image& depth, const ReferenceSettings& settings,
                      const ReferenceProgress& progress = {});

}  // namespace aolab
