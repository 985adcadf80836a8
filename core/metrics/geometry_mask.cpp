#include "metrics/error_metrics.hpp"

#include <cmath>

namespace aolab {

Image geometry_mask(const Image& reference) {
  Image mask{reference.width, reference.height, 1, std::vector<float>(reference.pixels.size())};
  for (std::size_t i = 0; i < mask.pixels.size(); ++i)
    mask.pixels[i] = std::isfinite(reference.pixels[i]) && reference.pixels[i] >= 0 ? 1.0f : 0.0f;
  return mask;
}

}  // namespace aolab
