#include "image/image.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdint>
#include <stdexcept>

namespace aolab {

void write_png(const std::filesystem::path& file, const Image& image, float value_scale) {
  const int out_channels = image.channels == 2 ? 3 : image.channels;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(image.width) * image.height * out_channels);
  for (int y = 0; y < image.height; ++y) {
    const int source_row = image.height - 1 - y;  // PNG rows run top to bottom
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < out_channels; ++c) {
        const float value = c < image.channels ? image.at(x, source_row, c) * value_scale : 0.0f;
        const float clamped = value > 0.0f ? std::min(value, 1.0f) : 0.0f;  // NaN writes 0
        bytes[(static_cast<std::size_t>(y) * image.width + x) * out_channels + c] =
            static_cast<std::uint8_t>(clamped * 255.0f + 0.5f);
      }
  }
  if (!stbi_write_png(file.string().c_str(), image.width, image.height, out_channels, bytes.data(),
                      image.width * out_channels))
    throw std::runtime_error(file.string() + ": cannot write PNG: " + std::strerror(errno));
}

Image read_png(const std::filesystem::path& file) {
  int width = 0, height = 0, channels = 0;
  std::uint8_t* bytes = stbi_load(file.string().c_str(), &width, &height, &channels, 0);
  if (!bytes) throw std::runtime_error(file.string() + ": cannot read PNG: " + stbi_failure_reason());
  Image image{width, height, channels, std::vector<float>(static_cast<std::size_t>(width) * height * channels)};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c)
        image.at(x, height - 1 - y, c) = bytes[(static_cast<std::size_t>(y) * width + x) * channels + c] / 255.0f;
  stbi_image_free(bytes);
  return image;
}

}  // namespace aolab
