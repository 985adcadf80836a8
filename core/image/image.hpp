// Float images and their files. Rows are stored bottom to top, as OpenGL reads them back and as
// PFM stores them; PNG writing flips.
#pragma once

#include <filesystem>
#include <vector>

namespace aolab {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<float> pixels;

  float& at(int x, int y, int channel = 0) { return pixels[(static_cast<std::size_t>(y) * width + x) * channels + channel]; }
  float at(int x, int y, int channel = 0) const {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + channel];
  }
};

// PFM: "Pf" (1 channel) or "PF" (3 channels; a 2- or 4-channel image writes its first 3, padding with 0).
void write_pfm(const std::filesystem::path& file, const Image& image);
Image read_pfm(const std::filesystem::path& file);

// 8-bit PNG of `value_scale * value`, clamped to [0, 1]; 1, 3 or 4 channels written as such, 2 padded.
void write_png(const std::filesystem::path& file, const Image& image, float value_scale = 1.0f);
// Values in [0, 1], rows bottom to top, the file's channel count.
Image read_png(const std::filesystem::path& file);

}  // namespace aolab
