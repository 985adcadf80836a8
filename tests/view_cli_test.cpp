// `aolab view` in a real window: run under Xvfb (scripts/test.sh runs the suite in xvfb-run), it
// renders a few frames with its panels drawn, writes the window's PNG and exits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "test_support.hpp"

namespace aolab::test {
namespace {

const std::string kConfig = std::string(AOLAB_SOURCE_DIR) + "/configs/alchemy.yaml";
constexpr int kWidth = 640, kHeight = 360;
constexpr int kPanelRight = 410;  // the panel window spans x in [8, 408]

void require_display() {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "the viewer tests need an X display: run them as scripts/test.sh does, "
                                      "under xvfb-run -a -s \"-screen 0 1280x800x24\"";
}

std::string view(const std::string& options, const std::filesystem::path& screenshot) {
  const CommandResult result =
      run_cli("view " + kConfig + " --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
              " --frames 3 --screenshot " + screenshot.string() + " " + options);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return result.output;
}

// Mean absolute difference over columns [x0, x1) of two same-size RGB images.
double difference(const Image& a, const Image& b, int x0, int x1) {
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(a.at(x, y, c) - b.at(x, y, c));
  return sum / (static_cast<double>(a.height) * (x1 - x0) * 3);
}

TEST(ViewCli, ShowsTheRenderedImageBesideItsPanels) {
  require_display();
  const std::filesystem::path dir = temp_dir();
  const std::string output = view("", dir / "window.png");
  EXPECT_NE(output.find("% of the frame"), std::string::npos) << output;
  const CommandResult headless =
      run_cli("run " + kConfig + " --size 640x360 --frames 1 --warmup 0 --out " + dir.string());
  ASSERT_EQ(headless.exit_code, 0) << headless.output;

  const Image window = read_png(dir / "window.png");
  const Image final_image = read_png(dir / "final.png");
  ASSERT_EQ(window.width, kWidth);
  ASSERT_EQ(window.height, kHeight);
  EXPECT_LT(difference(window, final_image, kPanelRight + 10, kWidth), 1.0 / 255.0)
      << "beside the panels the window shows the pipeline's final image";
  EXPECT_GT(difference(window, final_image, 20, kPanelRight - 20), 0.05) << "the panels are drawn over it";
}

TEST(ViewCli, EachOutputChoiceShowsADifferentImage) {
  require_display();
  const std::filesystem::path dir = temp_dir();
  const std::vector<std::string> shown = {"final", "ao.ao", "gbuffer.depth", "gbuffer.normal", "error"};
  std::vector<Image> images;
  for (const std::string& label : shown) {
    const std::string output = view("--show " + label, dir / (label + ".png"));
    if (label == "error") {
      EXPECT_NE(output.find("RMSE"), std::string::npos) << output;
    }
    images.push_back(read_png(dir / (label + ".png")));
  }
  for (std::size_t i = 0; i < images.size(); ++i)
    for (std::size_t j = i + 1; j < images.size(); ++j)
      EXPECT_GT(difference(images[i], images[j], kPanelRight + 10, kWidth), 0.01) << shown[i] << " vs " << shown[j];
}

TEST(ViewCli, ShowsTheLevelsMssaoInspects) {
  require_display();
  const std::filesystem::path dir = temp_dir();
  const std::string mssao = std::string(AOLAB_SOURCE_DIR) + "/configs/bench/study/mssao.yaml";  // the study weights
  std::vector<Image> images;
  for (const char* label : {"ao/level0", "ao/level2"}) {
    const CommandResult result =
        run_cli("view " + mssao + " --scene forge --view front --size 640x360 --frames 3 --show " + label +
                " --screenshot " + (dir / "level.png").string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
    images.push_back(read_png(dir / "level.png"));
  }
  EXPECT_GT(difference(images[0], images[1], kPanelRight + 10, kWidth), 0.01);
  const Stats level2 = channel_stats(images[1], 0);
  EXPECT_GT(level2.variance, 1e-4) << "a coarse level is an image of its own, not the fallback";
}

TEST(ViewCli, RefusesAnImageThePipelineDoesNotMake) {
  require_display();
  const CommandResult result = run_cli("view " + kConfig + " --size 64x64 --frames 1 --show ao.normal");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("--show ao.normal: this pipeline shows final, gbuffer.depth"), std::string::npos)
      << result.output;
}

TEST(ViewCli, WithoutADisplaySaysHowToGetOne) {
  const CommandResult result =
      run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(AOLAB_CLI) + " view " + kConfig + " 2>&1");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output,
            "aolab view: no display (set DISPLAY, or run under xvfb-run; `aolab run --watch` works headless)\n");
}

TEST(ViewCli, ABadConfigFailsBeforeAWindowOpens) {
  const CommandResult result = run_cli("view " + kConfig + " --set ao.radius=-1");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("--set ao.radius=-1: error:"), std::string::npos) << result.output;
  const CommandResult frames = run_cli("view " + kConfig + " --frames 1000000");
  EXPECT_EQ(frames.exit_code, 2);
  EXPECT_NE(frames.output.find("--frames expects an integer from 1 to 100000, got '1000000'"), std::string::npos)
      << frames.output;
}

}  // namespace
}  // namespace aolab::test
