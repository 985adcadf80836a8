// How each slot format maps to OpenGL.
#pragma once

#include <aolab/plugin.hpp>

#include <glad/gl.h>

#include <cstddef>

namespace aolab {

struct GlFormat {
  GLenum internal_format;
  int channels;
  std::size_t bytes_per_pixel;
};

GlFormat gl_format(Format format);
GLenum gl_pixel_format(int channels);  // GL_RED .. GL_RGBA

}  // namespace aolab
