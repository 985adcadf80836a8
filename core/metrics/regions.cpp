#include "metrics/regions.hpp"

#include <cmath>

namespace aolab {

Image border_band(const Image& geometry, float fraction) {
  const long columns = std::lround(static_cast<double>(fraction) * geometry.width);
  const long rows = std::lround(static_cast<double>(fraction) * geometry.height);
  Image band{geometry.width, geometry.height, 1, std::vector<float>(geometry.pixels.size(), 0.0f)};
  for (int y = 0; y < geometry.height; ++y)
    for (int x = 0; x < geometry.width; ++x) {
      const bool outer = x < columns || x >= geometry.width - columns || y < rows || y >= geometry.height - rows;
      band.at(x, y) = outer && geometry.at(x, y) != 0 ? 1.0f : 0.0f;
    }
  return band;
}

Image open_floor(const Image& geometry, const Image& reference) {
  Image open{geometry.width, geometry.height, 1, std::vector<float>(geometry.pixels.size(), 0.0f)};
  for (std::size_t i = 0; i < open.pixels.size(); ++i)
    open.pixels[i] = geometry.pixels[i] != 0 && reference.pixels[i] == 1.0f ? 1.0f : 0.0f;
  return open;
}

}  // namespace aolab
