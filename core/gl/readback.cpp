#include "gl/readback.hpp"

#include "gl/texture_format.hpp"

namespace aolab {

Image read_texture(const Texture& texture) { return read_texture_region(texture, 0, 0, texture.width, texture.height); }

Image read_texture_region(const Texture& texture, int x, int y, int width, int height) {
  const int channels = gl_format(texture.format).channels;
  Image image{width, height, channels, {}};
  image.pixels.resize(static_cast<std::size_t>(width) * height * channels);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureSubImage(texture.id, 0, x, y, 0, width, height, 1, gl_pixel_format(channels), GL_FLOAT,
                       static_cast<GLsizei>(image.pixels.size() * sizeof(float)), image.pixels.data());
  return image;
}

}  // namespace aolab
