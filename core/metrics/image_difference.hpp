// The study's perceptual measure (Resemble.js-style): the share of pixels that differ between two
// colour images, such as the final image with and without AO.
#pragma once

#include "image/image.hpp"

namespace aolab {

struct DifferentPixels {
  double ignore_nothing_percent = 0;  // any channel differs at all (8-bit values compared)
  double ignore_less_percent = 0;     // per-channel tolerance 16 of 255, brightness 16..240
};

// Colour images (3 or 4 channels, values in [0, 1]) of one size; throws std::invalid_argument
// otherwise. Every pixel counts, sky included, as the study compared whole images.
DifferentPixels different_pixels(const Image& a, const Image& b);

}  // namespace aolab
