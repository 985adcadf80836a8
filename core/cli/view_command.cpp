#include <cstdlib>
#include <iostream>

#include "cli/commands.hpp"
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

ViewArgs parse_view_args(std::span<const std::string> args) {
  ViewArgs parsed;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--frames")
      parsed.viewer.frames = parse_count(arg, reader.value_of(arg), 1, kMaxFrames);
    else if (arg == "--screenshot")
      parsed.viewer.screenshot = reader.value_of(arg);
    else if (arg == "--out")
      parsed.viewer.out = reader.value_of(arg);
    else if (arg == "--show")
      parsed.viewer.show = reader.value_of(arg);
    else if (arg == "--compare")
      parsed.compare = reader.value_of(arg);
    else if (arg == "--compare-view")
      parsed.viewer.compare_view = compare_view_named(reader.value_of(arg));
    else if (arg == "--no-share")
      parsed.viewer.share_passes = false;
    else if (!parsed.pipeline.parse("view", arg, reader))
      throw UsageError("unknown option '" + arg + "' for 'view'");
  }
  if (parsed.viewer.screenshot && parsed.viewer.frames == 0) parsed.viewer.frames = kScreenshotFrames;
  if (parsed.viewer.compare_view != CompareView::Split && !parsed.compare)
    throw UsageError("--compare-view needs --compare CONFIG_B");
  if (!parsed.viewer.share_passes && !parsed.compare) throw UsageError("--no-share needs --compare CONFIG_B");
  const ContextRequest& context = parsed.pipeline.context;
  if ((context.backend != Backend::Auto && context.backend != Backend::Glfw) || context.egl_device)
    throw UsageError("'view' renders in a window: it takes no --backend other than glfw, and no --device");
  return parsed;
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

}  // namespace

int view_command(std::span<const std::string> args) {
  ViewArgs parsed = parse_view_args(args);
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

}  // namespace aolab
