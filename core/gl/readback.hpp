#pragma once

#include "image/image.hpp"

#include <aolab/host.hpp>

namespace aolab {

// The texture's contents as floats, rows bottom to top, with the format's channel count.
Image read_texture(const Texture& texture);

}  // namespace aolab
