#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"
#include "pipeline/run_report.hpp"
#include "plugin/plugin_loader.hpp"
#include "scene/builtin_scenes.hpp"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

namespace aolab {

namespace {

struct RunArgs {
  std::filesystem::path config;
  std::filesystem::path out = "out";
  std::vector<std::string> overrides;
  int frames = 10;
  int warmup = 3;
  bool dump = false;
};

int parse_count(const std::string& option, const std::string& text, int minimum) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < minimum)
    throw UsageError(option + " expects an integer >= " + std::to_string(minimum) + ", got '" + text + "'");
  return value;
}

// --size WxH becomes two overrides, so it is validated like the config itself.
void add_size_overrides(const std::string& text, std::vector<std::string>& overrides) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) throw UsageError("--size expects WIDTHxHEIGHT (e.g. 1280x720), got '" + text + "'");
  overrides.push_back("output.width=" + text.substr(0, x));
  overrides.push_back("output.height=" + text.substr(x + 1));
}

RunArgs parse_run_args(std::span<const std::string> args) {
  RunArgs parsed;
  std::optional<std::filesystem::path> config;
  std::optional<std::string> view;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto next = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(arg + " expects a value");
      return args[++i];
    };
    if (arg == "--out") parsed.out = next();
    else if (arg == "--size") add_size_overrides(next(), parsed.overrides);
    else if (arg == "--scene") parsed.overrides.push_back("scene=" + next());
    else if (arg == "--view") view = next();
    else if (arg == "--set") parsed.overrides.push_back(next());
    else if (arg == "--frames") parsed.frames = parse_count(arg, next(), 1);
    else if (arg == "--warmup") parsed.warmup = parse_count(arg, next(), 0);
    else if (arg == "--dump") parsed.dump = true;
    else if (arg.starts_with("-")) throw UsageError("unknown option '" + arg + "' for 'run'");
    else if (config) throw UsageError("'run' takes one config file, got a second: '" + arg + "'");
    else config = arg;
  }
  if (!config) throw UsageError("'run' needs a config file, e.g. aolab run configs/alchemy.yaml");
  // --view replaces the config's camera with the view, before any --set, so --set camera.* wins.
  if (view) parsed.overrides.insert(parsed.overrides.begin(), "camera={view: " + *view + "}");
  parsed.config = *config;
  return parsed;
}

}  // namespace

int run_command(std::span<const std::string> args) {
  const RunArgs parsed = parse_run_args(args);

  PluginRegistry plugins;
  LoadReport report;
  load_plugins(plugin_search_path(), plugins, report);
  for (const std::string& problem : report.problems) std::cerr << "aolab: warning: " << problem << "\n";

  PipelineConfig config = load_pipeline(parsed.config, parsed.overrides, plugins, builtin_scene_names());
  // Passes render into their own targets; the context's default framebuffer is never read.
  std::unique_ptr<GlContext> context = create_context(ContextKind::Headless, 64, 64);
  PipelineRun run(plugins, std::move(config));
  const RunSummary summary{context->renderer(), parsed.warmup};

  std::cerr << "aolab: rendering " << parsed.warmup << " warm-up + " << parsed.frames << " frames at "
            << run.config().width << "x" << run.config().height << "\n";
  run.render(parsed.frames, parsed.warmup);

  std::filesystem::create_directories(parsed.out);
  write_final_png(parsed.out / "final.png", run);
  write_timings_json(parsed.out / "timings.json", run, summary);
  if (parsed.dump) {
    dump_outputs(parsed.out, run);
    write_camera_json(parsed.out / "camera.json", run);
  }
  print_timing_table(std::cout, run, summary);
  std::cout << "wrote " << (parsed.out / "final.png").string() << ", " << (parsed.out / "timings.json").string()
            << (parsed.dump ? " and every pass output" : "") << "\n";
  return 0;
}

}  // namespace aolab
