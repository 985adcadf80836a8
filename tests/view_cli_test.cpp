// `aolab view` in a real window: run under Xvfb (scripts/test.sh runs the suite in xvfb-run), it
// renders a few frames with its panels drawn, writes the window's PNG and exits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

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
  EXPECT_LT(difference(window, final_image, 0, 6), 1.0 / 255.0)
      << "so does the margin left of the panel, which the image is drawn around";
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

// A comparison wide enough that each half has columns beside the panels.
constexpr int kWideWidth = 1280, kWideHeight = 360, kDivider = kWideWidth / 2, kDividerMargin = 24;
const std::string kSao = std::string(AOLAB_SOURCE_DIR) + "/configs/sao.yaml";

Image final_of_run(const std::string& config, const std::string& options, const std::filesystem::path& dir) {
  const CommandResult result = run_cli("run " + config + " --frames 1 --warmup 0 --out " + dir.string() + " " + options);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return read_png(dir / "final.png");
}

// SAO at 2.7 times the configs/sao.yaml intensity: the final images differ enough that the
// comparisons below can tell A's from B's.
std::filesystem::path dark_sao(const std::filesystem::path& dir) {
  std::ifstream file(kSao);
  std::string yaml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  yaml.replace(yaml.find("sigma: 3.675"), 12, "sigma: 10");
  return write_file(dir / "dark_sao.yaml", yaml);
}

std::string compare(const std::filesystem::path& b, const std::string& options, const std::filesystem::path& screenshot) {
  const CommandResult result =
      run_cli("view " + kConfig + " --compare " + b.string() + " --size " + std::to_string(kWideWidth) + "x" +
              std::to_string(kWideHeight) + " --screenshot " + screenshot.string() + " " + options);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return result.output;
}

TEST(ViewCli, ComparesTwoPipelinesSplitAtTheDivider) {
  require_display();
  const std::filesystem::path dir = temp_dir();
  const std::string output = compare(dark_sao(dir), "--frames 30", dir / "split.png");
  EXPECT_NE(output.find("aolab view: ao ms: A "), std::string::npos) << "both passes' timings: " << output;
  const std::string size = "--size " + std::to_string(kWideWidth) + "x" + std::to_string(kWideHeight);
  const Image a = final_of_run(kConfig, size, dir / "a");
  const Image b = final_of_run(dark_sao(dir).string(), size, dir / "b");
  const Image window = read_png(dir / "split.png");
  ASSERT_EQ(window.width, kWideWidth);
  const int left = kPanelRight + 10, left_end = kDivider - kDividerMargin, right = kDivider + kDividerMargin;
  const double left_from_a = difference(window, a, left, left_end), right_from_b = difference(window, b, right, kWideWidth);
  EXPECT_LT(left_from_a, 1.0 / 255.0) << "A left of the divider";
  EXPECT_LT(right_from_b, 1.0 / 255.0) << "B right of it";
  EXPECT_GT(difference(a, b, left, left_end), 4 * left_from_a + 0.5 / 255.0) << "A's half is A's image, not B's";
  EXPECT_GT(difference(a, b, right, kWideWidth), 4 * right_from_b + 0.5 / 255.0) << "B's half is B's image, not A's";

  EXPECT_NE(output.find("aolab view: gbuffer ms: A "), std::string::npos) << output;
  EXPECT_NE(output.find(", B shared\n"), std::string::npos) << "B takes A's G-buffer: " << output;
  const std::string unshared = compare(dark_sao(dir), "--frames 3 --no-share", dir / "unshared.png");
  EXPECT_EQ(unshared.find(", B shared"), std::string::npos) << unshared;
  EXPECT_EQ(difference(read_png(dir / "unshared.png"), window, left, kWideWidth), 0.0)
      << "B drawing its own G-buffer shows the same split";
}

// What the display shader draws for a difference d (as the error view): white at 0, blue below,
// red above, full colour at 0.5.
float diverging(float d, int channel) {
  const float t = std::clamp(d / 0.5f, -1.0f, 1.0f);
  const float darker[] = {0.15f, 0.3f, 0.9f}, brighter[] = {0.85f, 0.15f, 0.1f};
  return t < 0 ? 1.0f + (darker[channel] - 1.0f) * -t : 1.0f + (brighter[channel] - 1.0f) * t;
}

TEST(ViewCli, TheDifferenceViewShowsAMinusBInTheErrorColours) {
  require_display();
  const std::filesystem::path dir = temp_dir();
  compare(dark_sao(dir), "--compare-view difference --frames 3", dir / "difference.png");
  const std::string size = "--size " + std::to_string(kWideWidth) + "x" + std::to_string(kWideHeight);
  const Image a = final_of_run(kConfig, size, dir / "a");
  const Image b = final_of_run(dark_sao(dir).string(), size, dir / "b");
  Image expected = a, white = a;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto grey = [&](const Image& image) { return (image.at(x, y, 0) + image.at(x, y, 1) + image.at(x, y, 2)) / 3.0f; };
      for (int c = 0; c < 3; ++c) {
        expected.at(x, y, c) = diverging(grey(a) - grey(b), c);
        white.at(x, y, c) = 1.0f;
      }
    }
  const Image window = read_png(dir / "difference.png");
  EXPECT_LT(difference(window, expected, kPanelRight + 10, kWideWidth), 1.0 / 255.0);
  EXPECT_GT(difference(expected, white, kPanelRight + 10, kWideWidth), 2.0 / 255.0) << "A and B differ somewhere";
}

// The number after `key` in `text`, or NaN.
double number_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + key.size()));
}

TEST(ViewCli, TheComparisonTableReadsEachRunsRmse) {
  require_display();
  const std::filesystem::path dir = temp_dir();
  const std::string options = "--size 320x180 --set ao.radius=0.75";  // one radius: one reference for both
  const CommandResult view = run_cli("view " + kConfig + " --compare " + kSao + " --show error --frames 3 " + options);
  ASSERT_EQ(view.exit_code, 0) << view.output;
  const std::size_t line = view.output.find("against the reference, RMSE: ");
  ASSERT_NE(line, std::string::npos) << view.output;
  const std::string rmse = view.output.substr(line, view.output.find('\n', line) - line);
  const double a = number_after(rmse, ": A "), b = number_after(rmse, ", B ");
  for (const auto& [config, table_rmse] : {std::pair{kConfig, a}, std::pair{kSao, b}}) {
    const CommandResult run = run_cli("run " + config + " --reference --frames 1 --warmup 0 --out " + dir.string() + " " + options);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const double run_rmse = number_after(run.output, "\nblur.ao");
    EXPECT_NEAR(table_rmse, run_rmse, 0.0005 + 1e-9) << config << "\n" << view.output << run.output;
  }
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
  const CommandResult missing_b = run_cli("view " + kConfig + " --compare /nonexistent/b.yaml");
  EXPECT_EQ(missing_b.exit_code, 2);
  EXPECT_EQ(missing_b.output, "/nonexistent/b.yaml: error: cannot read file\n");
  const CommandResult view_without_b = run_cli("view " + kConfig + " --compare-view difference");
  EXPECT_EQ(view_without_b.exit_code, 2);
  EXPECT_EQ(view_without_b.output, "aolab: --compare-view needs --compare CONFIG_B\n");
  const CommandResult share_without_b = run_cli("view " + kConfig + " --no-share");
  EXPECT_EQ(share_without_b.exit_code, 2);
  EXPECT_EQ(share_without_b.output, "aolab: --no-share needs --compare CONFIG_B\n");
}

}  // namespace
}  // namespace aolab::test
