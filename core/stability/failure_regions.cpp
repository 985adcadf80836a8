#include "stability/failure_regions.hpp"

#include "reference/pixel_geometry.hpp"

#include <algorithm>

namespace aolab {
namespace {

Image empty_mask(const Image& depth) { return {depth.width, depth.height, 1, std::vector<float>(depth.pixels.size(), 0.0f)}; }

// Whether some pixel of row `y` from x + step to x + step * width_px (inside the image) is sky or
// farther than `limit`.
bool farther_along_row(const Image& depth, const Camera& camera, int x, int y, int step, int width_px, float limit) {
  for (int i = 1; i <= width_px; ++i) {
    const int at = x + step * i;
    if (at < 0 || at >= depth.width) return false;
    if (is_sky(depth.at(at, y), camera) || depth.at(at, y) > limit) return true;
  }
  return false;
}

// Whether some pixel of row `y` from x + step to x + step * width_px (inside the image) is in `mask`
// and nearer than `limit`.
bool nearer_in_mask_along_row(const Image& depth, const Image& mask, int x, int y, int step, int width_px, float limit) {
  for (int i = 1; i <= width_px; ++i) {
    const int at = x + step * i;
    if (at < 0 || at >= depth.width) return false;
    if (mask.at(at, y) != 0.0f && depth.at(at, y) < limit) return true;
  }
  return false;
}

}  // namespace

Image far_side_band(const Image& depth, const Camera& camera, int band_px, float depth_jump) {
  Image band = empty_mask(depth);
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const float z = depth.at(x, y);
      if (is_sky(z, camera)) continue;
      for (int v = std::max(0, y - band_px); v <= std::min(depth.height - 1, y + band_px) && band.at(x, y) == 0; ++v)
        for (int u = std::max(0, x - band_px); u <= std::min(depth.width - 1, x + band_px); ++u)
          if (depth.at(u, v) < z * (1.0f - depth_jump)) {
            band.at(x, y) = 1.0f;
            break;
          }
    }
  return band;
}

Image thin_parts(const Image& depth, const Camera& camera, int width_px, float depth_jump) {
  Image thin = empty_mask(depth);
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const float z = depth.at(x, y);
      if (is_sky(z, camera)) continue;
      const float limit = z * (1.0f + depth_jump);
      if (farther_along_row(depth, camera, x, y, -1, width_px, limit) &&
          farther_along_row(depth, camera, x, y, 1, width_px, limit))
        thin.at(x, y) = 1.0f;
    }
  return thin;
}

Image behind_thin_parts(const Image& depth, const Camera& camera, float reach, float depth_jump) {
  const Image thin = thin_parts(depth, camera, 6, depth_jump);
  const int reach_px = std::max(1, static_cast<int>(reach * static_cast<float>(depth.width)));
  Image behind = empty_mask(depth);
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const float z = depth.at(x, y);
      if (is_sky(z, camera) || thin.at(x, y) != 0.0f) continue;
      const float limit = z * (1.0f - depth_jump);
      if (nearer_in_mask_along_row(depth, thin, x, y, -1, reach_px, limit) &&
          nearer_in_mask_along_row(depth, thin, x, y, 1, reach_px, limit))
        behind.at(x, y) = 1.0f;
    }
  return behind;
}

}  // namespace aolab
