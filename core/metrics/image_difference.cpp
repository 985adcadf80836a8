#include "metrics/image_difference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace aolab {

namespace {

// Resemble.js's "ignoreLess": a channel differs when its 8-bit values are 16 or more apart.
constexpr int kIgnoreLessTolerance = 16;

// As an 8-bit image stores it; NaN reads as 0.
int to_8bit(float value) {
  if (!(value > 0.0f)) return 0;
  if (value >= 1.0f) return 255;
  return static_cast<int>(std::lround(value * 255.0f));
}

// Red, green, blue, alpha; a 3-channel image is opaque.
std::array<int, 4> rgba(const Image& image, std::size_t pixel) {
  const float* values = image.pixels.data() + pixel * image.channels;
  return {to_8bit(values[0]), to_8bit(values[1]), to_8bit(values[2]), image.channels == 4 ? to_8bit(values[3]) : 255};
}

int largest_channel_difference(const Image& a, const Image& b, std::size_t pixel) {
  const std::array<int, 4> first = rgba(a, pixel), second = rgba(b, pixel);
  int largest = 0;
  for (std::size_t c = 0; c < first.size(); ++c) largest = std::max(largest, std::abs(first[c] - second[c]));
  return largest;
}

void require_colour_pair(const Image& a, const Image& b) {
  for (const Image* image : {&a, &b})
    if (image->channels != 3 && image->channels != 4)
      throw std::invalid_argument("different_pixels compares colour images (3 or 4 channels), got " +
                                  std::to_string(image->channels) + " channel(s)");
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("different_pixels: the images are " + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                std::to_string(b.height) + ": sizes must match");
}

}  // namespace

DifferentPixels different_pixels(const Image& a, const Image& b) {
  require_colour_pair(a, b);
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  std::size_t any = 0, beyond_tolerance = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    const int difference = largest_channel_difference(a, b, i);
    any += difference > 0;
    beyond_tolerance += difference >= kIgnoreLessTolerance;
  }
  const double percent = pixels ? 100.0 / static_cast<double>(pixels) : 0.0;
  return {static_cast<double>(any) * percent, static_cast<double>(beyond_tolerance) * percent};
}

}  // namespace aolab
