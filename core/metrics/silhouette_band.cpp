#include "metrics/regions.hpp"

#include <algorithm>
#include <cmath>

namespace aolab {

namespace {

bool breaks_surface(const Image& geometry, const Image& depth, int x, int y, int nx, int ny, float depth_jump) {
  if (nx < 0 || ny < 0 || nx >= geometry.width || ny >= geometry.height) return false;
  if (geometry.at(nx, ny) == 0) return true;
  const float here = depth.at(x, y), there = depth.at(nx, ny);
  return std::abs(here - there) > depth_jump * std::min(here, there);
}

Image discontinuities(const Image& geometry, const Image& depth, float depth_jump) {
  Image edges{geometry.width, geometry.height, 1, std::vector<float>(geometry.pixels.size(), 0.0f)};
  for (int y = 0; y < geometry.height; ++y)
    for (int x = 0; x < geometry.width; ++x) {
      if (geometry.at(x, y) == 0) continue;
      const bool edge = breaks_surface(geometry, depth, x, y, x - 1, y, depth_jump) ||
                        breaks_surface(geometry, depth, x, y, x + 1, y, depth_jump) ||
                        breaks_surface(geometry, depth, x, y, x, y - 1, depth_jump) ||
                        breaks_surface(geometry, depth, x, y, x, y + 1, depth_jump);
      edges.at(x, y) = edge ? 1.0f : 0.0f;
    }
  return edges;
}

// Marks every pixel within `radius` of a marked one along (dx, dy); along rows then along columns
// this covers the (2 radius + 1)^2 square, i.e. Chebyshev distance.
Image dilate_along(const Image& mask, int radius, int dx, int dy) {
  Image out{mask.width, mask.height, 1, std::vector<float>(mask.pixels.size(), 0.0f)};
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      for (int k = -radius; k <= radius && out.at(x, y) == 0; ++k) {
        const int sx = x + k * dx, sy = y + k * dy;
        if (sx >= 0 && sy >= 0 && sx < mask.width && sy < mask.height && mask.at(sx, sy) != 0) out.at(x, y) = 1.0f;
      }
  return out;
}

}  // namespace

Image silhouette_band(const Image& geometry, const Image& depth, int band_px, float depth_jump) {
  Image band = dilate_along(dilate_along(discontinuities(geometry, depth, depth_jump), band_px, 1, 0), band_px, 0, 1);
  for (std::size_t i = 0; i < band.pixels.size(); ++i)
    if (geometry.pixels[i] == 0) band.pixels[i] = 0.0f;
  return band;
}

}  // namespace aolab
