#pragma once

#include "image/image.hpp"

#include <aolab/host.hpp>

namespace aolab {

// The texture's contents as floats, rows bottom to top, with the format's channel count.
Image read_texture(const Texture& texture);
// The `width` x `height` pixels of level 0 whose first column is `x` and first row `y`, likewise.
Image read_texture_region(const Texture& texture, int x, int y, int width, int height);

}  // namespace aolab
