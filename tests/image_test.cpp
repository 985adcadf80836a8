#include "image/image.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

namespace aolab::test {
namespace {

TEST(Pfm, RoundTripsFloatsExactly) {
  Image image{3, 2, 1, {0.0f, 0.25f, 1.0f, -2.5f, 1e-7f, 123456.0f}};
  const auto file = temp_dir() / "a.pfm";
  write_pfm(file, image);
  const Image back = read_pfm(file);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.channels, 1);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST(Pfm, StoresRowsBottomToTopWithALittleEndianHeader) {
  Image image{1, 2, 1, {1.0f, 2.0f}};  // row 0 is the bottom row
  const auto file = temp_dir() / "b.pfm";
  write_pfm(file, image);
  std::ifstream in(file, std::ios::binary);
  std::string header((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(header.substr(0, 12), "Pf\n1 2\n-1.0\n");
  float first;
  std::memcpy(&first, header.data() + 12, 4);
  EXPECT_EQ(first, 1.0f);
}

TEST(Pfm, FourChannelImagesKeepTheirColour) {
  Image image{1, 1, 4, {0.1f, 0.2f, 0.3f, 1.0f}};
  const auto file = temp_dir() / "c.pfm";
  write_pfm(file, image);
  const Image back = read_pfm(file);
  EXPECT_EQ(back.channels, 3);
  EXPECT_EQ(back.pixels, (std::vector<float>{0.1f, 0.2f, 0.3f}));
}

TEST(Pfm, ABadFileNamesItself) {
  const auto file = write_file(temp_dir() / "bad.pfm", "P6\n1 1\n255\n");
  try {
    read_pfm(file);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()), file.string() + ": not a PFM file (expected 'Pf' or 'PF', width, height, scale)");
  }
}

}  // namespace
}  // namespace aolab::test
