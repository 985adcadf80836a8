// `aolab compare`, run as a user would.
#include "image/image.hpp"
#include "metrics/error_metrics.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

Image filled(int width, int height, int channels, float value) {
  return Image{width, height, channels, std::vector<float>(static_cast<std::size_t>(width) * height * channels, value)};
}

// 20x10 visibility: the left 4 columns open (1), the rest 0.5, the top 2 rows sky.
Image reference_image() {
  Image image = filled(20, 10, 1, 0.5f);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) image.at(x, y) = y >= 8 ? kNoGeometry : (x < 4 ? 1.0f : 0.5f);
  return image;
}

// The reference darkened by 0.25 everywhere: every statistic is a round number.
Image estimate_image() {
  Image image = reference_image();
  for (float& value : image.pixels) value -= 0.25f;
  return image;
}

fs::path write_image(const fs::path& file, const Image& image) {
  write_pfm(file, image);
  return file;
}

struct Files {
  fs::path reference, estimate;
};

Files write_pair(const fs::path& dir) {
  return {write_image(dir / "reference.pfm", reference_image()), write_image(dir / "estimate.pfm", estimate_image())};
}

TEST(CompareCli, PrintsATableOfAllPixelsAndEachRegion) {
  const Files files = write_pair(temp_dir());
  const CommandResult result = run_cli("compare " + files.reference.string() + " " + files.estimate.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "all               160  0.250000  0.250000  -0.250000  0.250000")) << result.output;
  EXPECT_TRUE(contains(result.output, "open_floor         32")) << result.output;
  EXPECT_TRUE(contains(result.output, "border")) << result.output;
  EXPECT_FALSE(contains(result.output, "silhouette")) << result.output;
}

TEST(CompareCli, JsonHoldsEveryStatistic) {
  const Files files = write_pair(temp_dir());
  const CommandResult result = run_cli("compare " + files.reference.string() + " " + files.estimate.string() + " --json");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* expected : {"\"width\": 20", "\"ao\": {", "\"all\": {", "\"pixels\": 160", "\"rmse\": 0.25",
                               "\"bias\": -0.25", "\"p99_abs\": 0.25", "\"fit_offset\": 0.25", "\"open_floor\": {",
                               "\"pixels\": 32", "\"border\": {"})
    EXPECT_TRUE(contains(result.output, expected)) << expected << " in\n" << result.output;
}

TEST(CompareCli, UsesTheDepthBesideTheReferenceForTheSilhouette) {
  const fs::path dir = temp_dir();
  const Files files = write_pair(dir);
  write_image(dir / "depth.pfm", filled(20, 10, 1, 4.0f));
  const CommandResult result = run_cli("compare " + files.reference.string() + " " + files.estimate.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "silhouette band from " + (dir / "depth.pfm").string())) << result.output;
  // Rows 7, 6 and 5 lie within 2 pixels of the sky: 3 rows of 20.
  EXPECT_TRUE(contains(result.output, "silhouette         60")) << result.output;
}

TEST(CompareCli, MaskLimitsThePixelsThatCount) {
  const fs::path dir = temp_dir();
  const Files files = write_pair(dir);
  Image mask = filled(20, 10, 1, 0.0f);
  for (int x = 0; x < 20; ++x) mask.at(x, 0) = 1.0f;
  const fs::path mask_file = write_image(dir / "mask.pfm", mask);
  const CommandResult result =
      run_cli("compare " + files.reference.string() + " " + files.estimate.string() + " --mask " + mask_file.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "all                20")) << result.output;
}

TEST(CompareCli, ColourImagesGiveThePercentOfPixelsDifferent) {
  const fs::path dir = temp_dir();
  Image changed = filled(10, 10, 3, 0.5f);
  changed.at(2, 2, 0) = 0.52f;  // 5 levels of 255: within ignore-less's tolerance
  const fs::path a = write_image(dir / "a.pfm", filled(10, 10, 3, 0.5f));
  const fs::path b = write_image(dir / "b.pfm", changed);
  const CommandResult result = run_cli("compare " + a.string() + " " + b.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "ignore nothing 1.0000 %, ignore less 0.0000 %")) << result.output;
  const CommandResult json = run_cli("compare " + a.string() + " " + b.string() + " --json");
  EXPECT_TRUE(contains(json.output, "\"ignore_nothing_percent\": 1")) << json.output;
}

TEST(CompareCli, MismatchedSizesAreOneLineWithExitCode2) {
  const fs::path dir = temp_dir();
  const fs::path a = write_image(dir / "a.pfm", filled(320, 180, 1, 0.5f));
  const fs::path b = write_image(dir / "b.pfm", filled(640, 360, 1, 0.5f));
  const CommandResult result = run_cli("compare " + a.string() + " " + b.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, "aolab: " + a.string() + " is 320x180, " + b.string() + " is 640x360: sizes must match\n");
}

TEST(CompareCli, UnusableFilesAreNamed) {
  const fs::path dir = temp_dir();
  const Files files = write_pair(dir);
  const CommandResult missing = run_cli("compare " + (dir / "missing.pfm").string() + " " + files.estimate.string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.output, "aolab: " + (dir / "missing.pfm").string() + ": no such file\n");
  const fs::path text = write_file(dir / "notes.pfm", "hello");
  const CommandResult unreadable = run_cli("compare " + files.reference.string() + " " + text.string());
  EXPECT_EQ(unreadable.exit_code, 2);
  EXPECT_TRUE(contains(unreadable.output, text.string() + ": not a PFM file")) << unreadable.output;
  const fs::path colour = write_image(dir / "colour.pfm", filled(20, 10, 3, 0.5f));
  const CommandResult channels = run_cli("compare " + files.reference.string() + " " + colour.string());
  EXPECT_EQ(channels.exit_code, 2);
  EXPECT_TRUE(contains(channels.output, "channel counts must match")) << channels.output;
}

}  // namespace
}  // namespace aolab::test
