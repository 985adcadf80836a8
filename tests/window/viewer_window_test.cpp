// The viewer in a real window, driven frame by frame: resizing it, and files edited under it. A
// process of their own (not aolab_tests): a window's GL context and the OSMesa one of the other
// tests do not share a process. Run under Xvfb, as scripts/test.sh does.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gl/glfw_context.hpp"
#include "pipeline/live_pipeline.hpp"
#include "pipeline/target_pool.hpp"
#include "plugin/plugin_loader.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"
#include "viewer/viewer.hpp"

namespace aolab::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kPatience = std::chrono::seconds(10);  // waited in full only when a change goes unseen

std::string pipeline(const std::string& ao_params, const std::string& scene = "corner") {
  return "output: {width: 960, height: 540}\nscene: " + scene +
         "\ncamera: {eye: [2.2, 1.6, 2.6], target: [0, 0.3, 0], fov_y_deg: 55}\npasses:\n"
         "  - {name: gbuffer, plugin: gbuffer}\n"
         "  - {name: ao, plugin: alchemy, params: {" + ao_params + "}, inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}\n";
}

void save_by_rename(const fs::path& file, const std::string& text) {
  const fs::path temporary = file.string() + ".saving";
  std::ofstream(temporary) << text;
  fs::rename(temporary, file);
}

std::string read_text(const fs::path& file) {
  std::ostringstream text;
  text << std::ifstream(file).rdbuf();
  return text.str();
}

class ViewerWindowTest : public testing::Test {
 protected:
  void SetUp() override {
    const char* display = std::getenv("DISPLAY");
    ASSERT_TRUE(display && *display) << "run under xvfb-run -a -s \"-screen 0 1280x800x24\"";
  }

  static std::unique_ptr<LivePipeline> live_on(const fs::path& config) {
    PluginRegistry registry;
    LoadReport report;
    load_plugins({AOLAB_BUILD_PLUGIN_DIR}, registry, report);
    return std::make_unique<LivePipeline>(std::move(registry), [config](const PluginRegistry& plugins) {
      return load_pipeline(config, {}, plugins, builtin_scene_names());
    });
  }

  // A window of the config's size, the pipeline live on it and the viewer, as `aolab view` makes
  // them; with `compared_yaml`, B beside it (--compare).
  void open(const std::string& yaml, const std::string& compared_yaml = "") {
    write_file(config_, yaml);
    window_ = std::make_unique<GlfwContext>(960, 540);
    live_ = live_on(config_);
    std::unique_ptr<LivePipeline> compared;
    if (!compared_yaml.empty()) compared = live_on(write_file(folder_ / "b.yaml", compared_yaml));
    compared_ = compared.get();
    ViewerOptions options;
    options.out = folder_;
    viewer_ = std::make_unique<Viewer>(*window_, *live_, options, std::move(compared));
    viewer_->frame();
  }

  // Frames until `done` holds; false when it never did within kPatience.
  template <typename Done>
  bool frames_until(Done done) {
    const Clock::time_point start = Clock::now();
    while (!done()) {
      if (Clock::now() - start > kPatience) return false;
      viewer_->frame();
    }
    return true;
  }

  void TearDown() override {
    viewer_.reset();
    live_.reset();
    window_.reset();
  }

  const fs::path folder_ = temp_dir();
  const fs::path config_ = folder_ / "pipeline.yaml";
  std::unique_ptr<GlfwContext> window_;
  std::unique_ptr<LivePipeline> live_;
  LivePipeline* compared_ = nullptr;  // the viewer's
  std::unique_ptr<Viewer> viewer_;
};

TEST_F(ViewerWindowTest, AResizedWindowRendersAtItsSizeAndADragAllocatesNothing) {
  open(pipeline("samples: 4"));
  const std::size_t before_drag = TargetPool::textures_created();
  for (int step = 1; step < 16; ++step) {  // a drag: a new size every frame
    glfwSetWindowSize(window_->window(), 960 + 20 * step, 540 + 11 * step);
    viewer_->frame();
  }
  EXPECT_EQ(TargetPool::textures_created(), before_drag) << "no target is allocated while the edge is dragged";
  EXPECT_EQ(live_->run().config().width, 960);

  glfwSetWindowSize(window_->window(), 1280, 720);
  const Clock::time_point released = Clock::now();
  // The frame that takes up the new size renders at it.
  ASSERT_TRUE(frames_until([&] { return live_->run().config().width == 1280; }));
  const double seconds = std::chrono::duration<double>(Clock::now() - released).count();
  EXPECT_LT(seconds, 1.0) << "renders at the window's size within a second of the drag's end";
  EXPECT_EQ(live_->run().config().height, 720);
  EXPECT_EQ(live_->run().renderer().enlarged_frame().width, 1280);
  EXPECT_GT(TargetPool::textures_created(), before_drag) << "the targets were made anew, once";

  viewer_->save_screenshot(folder_ / "shot");
  const std::string timings = read_text(folder_ / "shot/timings.json");
  EXPECT_NE(timings.find("\"width\": 1280"), std::string::npos) << timings;
  EXPECT_NE(timings.find("\"height\": 720"), std::string::npos) << timings;
  EXPECT_EQ(read_png(folder_ / "shot/final.png").width, 1280);
  std::cout << "resize to 1280x720 rendered after " << seconds << " s\n";
}

TEST_F(ViewerWindowTest, AReloadedConfigKeepsTheSliderValueItDidNotChange) {
  open(pipeline("radius: 0.7, samples: 8"));
  ParamValues params = live_->run().config().passes[1].params;  // the radius slider's edit
  params.values[params.index_of("radius")] = {0.3};
  live_->run().set_params("ao", params);
  viewer_->frame();

  save_by_rename(config_, pipeline("radius: 0.7, samples: 6"));
  ASSERT_TRUE(frames_until([&] { return live_->run().config().passes[1].params.integer("samples") == 6; }));
  EXPECT_DOUBLE_EQ(live_->run().config().passes[1].params.number("radius"), 0.3);
}

TEST_F(ViewerWindowTest, AnEditedSceneFileRendersTheNewGeometry) {
  const std::string floor = "instances:\n  - {name: floor, shape: plane, size: [20, 20]}\n";
  write_file(folder_ / "scene.yaml", floor);
  open(pipeline("samples: 4", "scene.yaml"));
  const CameraConfig camera = live_->run().config().camera;
  const Image before = live_->run().read("gbuffer", "depth");

  save_by_rename(folder_ / "scene.yaml", floor + "  - {name: box, shape: box, size: [1, 1, 1], translate: [0, 0.5, 0]}\n");
  const Renderer* old_renderer = &live_->run().renderer();
  ASSERT_TRUE(frames_until([&] { return &live_->run().renderer() != old_renderer; }));
  viewer_->frame();
  const Image after = live_->run().read("gbuffer", "depth");
  const glm::ivec2 centre = project(live_->run(), {0.0f, 0.5f, 0.0f});
  EXPECT_LT(after.at(centre.x, centre.y), before.at(centre.x, centre.y) - 0.3f) << "the box is in front of the floor";
  EXPECT_EQ(live_->run().config().camera.eye, camera.eye) << "the camera stays where it was";
}

TEST_F(ViewerWindowTest, BFollowsAsCameraAndTheWindowsSize) {
  std::string b = pipeline("samples: 6");
  b.replace(b.find("eye: [2.2, 1.6, 2.6]"), 20, "eye: [4.0, 3.0, 4.0]");
  open(pipeline("samples: 4"), b);
  EXPECT_EQ(compared_->run().config().camera.eye, live_->run().config().camera.eye) << "B renders A's camera";

  glfwSetWindowSize(window_->window(), 1280, 720);
  ASSERT_TRUE(frames_until([&] { return compared_->run().config().width == 1280; }));
  EXPECT_EQ(live_->run().config().width, 1280);
  EXPECT_EQ(compared_->run().config().height, 720);

  std::string moved = pipeline("samples: 4");
  moved.replace(moved.find("eye: [2.2, 1.6, 2.6]"), 20, "eye: [2.0, 2.0, 3.0]");
  save_by_rename(config_, moved);
  ASSERT_TRUE(frames_until([&] { return live_->run().config().camera.eye == glm::vec3(2, 2, 3); }));
  EXPECT_EQ(compared_->run().config().camera.eye, glm::vec3(2, 2, 3)) << "A's camera moves B's";
  EXPECT_EQ(compared_->run().config().passes[1].params.integer("samples"), 6) << "B keeps its own parameters";
}

}  // namespace
}  // namespace aolab::test
