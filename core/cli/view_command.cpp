#include <cstdlib>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/pipeline_options.hpp"
#include "cli/usage_error.hpp"
#include "gl/glfw_context.hpp"
#include "pipeline/live_pipeline.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/scene_loader.hpp"
#include "viewer/viewer.hpp"

namespace aolab {

namespace {

constexpr const char* kNoDisplay =
    "aolab view: no display (set DISPLAY, or run under xvfb-run; `aolab run --watch` works headless)";
constexpr int kScreenshotFrames = 3;  // ImGui lays its windows out over the first frames

struct ViewArgs {
  PipelineOptions pipeline;
  std::optional<std::filesystem::path> compare;  // B's config file, read with A's options
  ViewerOptions viewer;

  PipelineOptions compared() const {
    PipelineOptions options = pipeline;
    options.config = compare;
    return options;
  }
};

CompareView compare_view_named(const std::string& name) {
  if (name == "split") return CompareView::Split;
  if (name == "A") return CompareView::A;
  if (name == "B") return CompareView::B;
  if (name == "difference") return CompareView::Difference;
  throw UsageError("--compare-view expects split, A, B or difference, got '" + name + "'");
}

void declare_view_options(CLI::App& command, ViewArgs& args) {
  add_config_argument(command, args.pipeline);
  add_pipeline_options(command, args.pipeline);
  add_path(command, "--compare", "CONFIG_B", args.compare,
           "shows CONFIG_B (read with the same options) beside it on the same camera, split by a draggable divider");
  add_parsed<CompareView>(command, "--compare-view", "VIEW", args.viewer.compare_view, compare_view_named,
                          "split, A, B or difference (A - B in the error's colours)")
      ->default_str("split");
  command.add_flag_callback("--no-share", [&args] { args.viewer.share_passes = false; },
                            "B draws every pass itself instead of taking A's outputs for the passes that compute the same "
                            "(its G-buffer, when both read the same one)");
  add_path(command, "--out", "DIR", args.viewer.out, "where \"save config\" and \"screenshot\" write");
  add_parsed<std::string>(command, "--show", "IMAGE", args.viewer.show, [](const std::string& name) { return name; },
                          "the image shown first: final, PASS.SLOT, reference or error")
      ->default_str(args.viewer.show);
  add_count(command, "--frames", args.viewer.frames, 1, kMaxFrames, "renders N frames and exits")->default_str("");
  add_path(command, "--screenshot", "FILE", args.viewer.screenshot, "writes the window's PNG after the last frame");
}

void check_view_args(ViewArgs& args) {
  if (args.viewer.screenshot && args.viewer.frames == 0) args.viewer.frames = kScreenshotFrames;
  if (args.viewer.compare_view != CompareView::Split && !args.compare)
    throw UsageError("--compare-view needs --compare CONFIG_B");
  if (!args.viewer.share_passes && !args.compare) throw UsageError("--no-share needs --compare CONFIG_B");
  const ContextRequest& context = args.pipeline.context;
  if ((context.backend != Backend::Auto && context.backend != Backend::Glfw) || context.egl_device)
    throw UsageError("'view' renders in a window: it takes no --backend other than glfw, and no --device");
}

bool has_display() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 && *x11) || (wayland && *wayland);
}

std::vector<std::string> scene_choices(const std::string& current) {
  std::vector<std::string> scenes = builtin_scene_names();
  if (scene_file_kind(current)) scenes.push_back(current);
  return scenes;
}

int view_command(ViewArgs& parsed) {
  check_view_args(parsed);
  PluginRegistry plugins = load_plugins_or_warn();
  const PipelineConfig config = parsed.pipeline.load("view", plugins);  // bad input fails before a window opens
  if (parsed.compare) parsed.compared().load("view", plugins);
  if (!has_display()) {
    std::cerr << kNoDisplay << "\n";
    return 2;
  }
  std::unique_ptr<GlfwContext> window;
  try {
    window = std::make_unique<GlfwContext>(config.width, config.height);
  } catch (const std::runtime_error& error) {
    std::cerr << kNoDisplay << "\n" << error.what() << "\n";
    return 2;
  }
  std::unique_ptr<LivePipeline> compared;
  if (parsed.compare)
    compared = std::make_unique<LivePipeline>(plugins, [options = parsed.compared()](const PluginRegistry& registry) {
      return options.load("view", registry);
    });
  LivePipeline live(std::move(plugins), [options = parsed.pipeline](const PluginRegistry& registry) {
    return options.load("view", registry);
  });
  parsed.viewer.scene_choices = scene_choices(config.scene);
  parsed.viewer.load_config = [options = parsed.pipeline](const std::filesystem::path& file,
                                                          const PluginRegistry& registry) {
    PipelineOptions with_file = options;
    with_file.config = file;
    return with_file.load("view", registry);
  };
  try {
    Viewer viewer(*window, live, std::move(parsed.viewer), std::move(compared));
    return viewer.run();
  } catch (const ViewerOptionError& error) {
    throw UsageError(error.what());
  }
}

}  // namespace

Command declare_view(CLI::App& aolab) {
  return declare_command<ViewArgs>(
      aolab, "view",
      "Renders the pipeline live in a window (GLFW), with panels for its timings, parameters, images and camera. The "
      "image shown is the final one, any pass output, the ray-traced reference or the signed error. Shaders, "
      "the config, plugins and the scene file reload when their files change, keeping the edits made in the window. "
      "The render follows the window's size (--size is the first). F1 hides the panels.",
      declare_view_options, view_command);
}

}  // namespace aolab
