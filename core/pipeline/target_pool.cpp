#include "pipeline/target_pool.hpp"

#include "gl/texture_format.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <stdexcept>
#include <string>

namespace aolab {

namespace {
std::atomic<std::size_t> textures_created_in_process{0};
}  // namespace

std::size_t TargetPool::textures_created() { return textures_created_in_process.load(); }

TargetPool::~TargetPool() {
  for (const Texture& texture : all_) glDeleteTextures(1, &texture.id);
}

Texture TargetPool::acquire(Format format, int width, int height, int levels) {
  auto match = std::find_if(free_.begin(), free_.end(), [&](const Texture& t) {
    return t.format == format && t.width == width && t.height == height && t.levels == levels;
  });
  if (match != free_.end()) {
    const Texture texture = *match;
    free_.erase(match);
    return texture;
  }
  if (levels < 1 || levels > static_cast<int>(std::bit_width(static_cast<unsigned>(std::max(width, height)))))
    throw std::invalid_argument("acquire: " + std::to_string(levels) + " mip levels do not fit a " + std::to_string(width) +
                                "x" + std::to_string(height) + " target");
  Texture texture{0, width, height, format, levels, 0};
  glCreateTextures(GL_TEXTURE_2D, 1, &texture.id);
  glTextureStorage2D(texture.id, levels, gl_format(format).internal_format, width, height);
  glTextureParameteri(texture.id, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(texture.id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(texture.id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture.id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  all_.push_back(texture);
  ++textures_created_in_process;
  for (int level = 0; level < levels; ++level) {
    const Texture image = texture.mip(level);
    bytes_allocated_ += gl_format(format).bytes_per_pixel * static_cast<std::size_t>(image.level_width()) *
                        static_cast<std::size_t>(image.level_height());
  }
  return texture;
}

void TargetPool::release(Texture texture) { free_.push_back(texture.mip(0)); }

}  // namespace aolab
