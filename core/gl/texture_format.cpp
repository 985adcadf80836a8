#include "gl/texture_format.hpp"

namespace aolab {

GlFormat gl_format(Format format) {
  switch (format) {
    case Format::R32F: return {GL_R32F, 1, 4};
    case Format::R16F: return {GL_R16F, 1, 2};
    case Format::RG16F: return {GL_RG16F, 2, 4};
    case Format::RGBA8: return {GL_RGBA8, 4, 4};
    case Format::RGBA16F: return {GL_RGBA16F, 4, 8};
    case Format::RGBA32UI: return {GL_RGBA32UI, 4, 16};
    case Format::R32UI: return {GL_R32UI, 1, 4};
  }
  return {GL_RGBA8, 4, 4};
}

GLenum gl_pixel_format(int channels) {
  switch (channels) {
    case 1: return GL_RED;
    case 2: return GL_RG;
    case 3: return GL_RGB;
    default: return GL_RGBA;
  }
}

}  // namespace aolab
