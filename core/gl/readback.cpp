#include "gl/readback.hpp"

#include "gl/texture_format.hpp"

namespace aolab {

Image read_texture(const Texture& texture) {
  const int channels = gl_format(texture.format).channels;
  Image image{texture.width, texture.height, channels, {}};
  image.pixels.resize(static_cast<std::size_t>(texture.width) * texture.height * channels);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(texture.id, 0, gl_pixel_format(channels), GL_FLOAT,
                    static_cast<GLsizei>(image.pixels.size() * sizeof(float)), image.pixels.data());
  return image;
}

}  // namespace aolab
