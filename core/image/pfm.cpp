#include "image/image.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace aolab {

namespace {

std::runtime_error file_error(const std::filesystem::path& file, const std::string& what) {
  return std::runtime_error(file.string() + ": " + what);
}

// The header's size against the bytes left in the file, before anything that size is allocated.
void check_data_size(const std::filesystem::path& file, std::ifstream& in, const Image& image) {
  const std::streampos data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const auto available = static_cast<std::uint64_t>(in.tellg() - data_start);
  in.seekg(data_start);
  const auto pixels = static_cast<std::uint64_t>(image.width) * static_cast<std::uint64_t>(image.height);
  const std::uint64_t pixel_bytes = static_cast<std::uint64_t>(image.channels) * sizeof(float);
  if (pixels > available / pixel_bytes)
    throw file_error(file, "truncated PFM data: the header's " + std::to_string(image.width) + "x" +
                               std::to_string(image.height) + " pixels need more than the " + std::to_string(available) +
                               " bytes the file has");
}

}  // namespace

void write_pfm(const std::filesystem::path& file, const Image& image) {
  const int out_channels = image.channels == 1 ? 1 : 3;
  std::ofstream out(file, std::ios::binary);
  if (!out) throw file_error(file, "cannot write file");
  // A negative scale declares little-endian floats.
  out << (out_channels == 1 ? "Pf" : "PF") << "\n" << image.width << " " << image.height << "\n-1.0\n";
  std::vector<float> row(static_cast<std::size_t>(image.width) * out_channels);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < out_channels; ++c)
        row[static_cast<std::size_t>(x) * out_channels + c] = c < image.channels ? image.at(x, y, c) : 0.0f;
    out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(float)));
  }
  if (!out) throw file_error(file, "write failed");
}

Image read_pfm(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw file_error(file, "cannot read file");
  std::string magic;
  Image image;
  double scale = 0;
  in >> magic >> image.width >> image.height >> scale;
  if (!in || (magic != "Pf" && magic != "PF") || image.width <= 0 || image.height <= 0 || scale == 0)
    throw file_error(file, "not a PFM file (expected 'Pf' or 'PF', width, height, scale)");
  in.get();  // the single whitespace after the header
  image.channels = magic == "Pf" ? 1 : 3;
  check_data_size(file, in, image);
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height * image.channels);
  in.read(reinterpret_cast<char*>(image.pixels.data()),
          static_cast<std::streamsize>(image.pixels.size() * sizeof(float)));
  if (!in) throw file_error(file, "truncated PFM data");
  const bool file_little_endian = scale < 0;
  if (file_little_endian != (std::endian::native == std::endian::little))
    for (float& value : image.pixels) {
      std::uint32_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      bits = __builtin_bswap32(bits);
      std::memcpy(&value, &bits, sizeof bits);
    }
  return image;
}

}  // namespace aolab
