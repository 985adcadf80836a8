#include "bench/report_script.hpp"
#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/output_folder.hpp"
#include "cli/progress_bar.hpp"
#include "cli/reference_options.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"
#include "pipeline/config_overrides.hpp"
#include "io/config_values.hpp"
#include "reference/pixel_geometry.hpp"
#include "reference/run_reference.hpp"
#include "stability/stability_report.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

namespace aolab {
namespace {

constexpr int kMaxStabilityFrames = 1000;
constexpr const char* kDefaultSize = "320x180";
constexpr int kDefaultRays = 256;

struct StabilityArgs {
  std::vector<std::filesystem::path> configs;
  PipelineOptions pipeline;  // without a config: each of `configs` in turn
  StabilitySettings settings;
  std::vector<float> radii = kDefaultCaseRadii;
  std::filesystem::path out = "out/stability";
  bool no_report = false;
};

// Where jitter and orbit are measured when neither --scene nor --view is given.
constexpr const char* kDefaultScene = "forge";
constexpr const char* kDefaultView = "front";

std::string radii_text(const std::vector<float>& radii) {
  std::string text;
  for (float radius : radii) text += (text.empty() ? "" : ",") + format_number(radius);
  return text;
}

void declare_stability_options(CLI::App& command, StabilityArgs& args) {
  add_paths(command, "configs", "CONFIG", args.configs, "the techniques' pipeline files")->required();
  add_path(command, "--out", "DIR", args.out, "where stability.json, stability.csv, images/ and charts/ go");
  add_frame_options(command, args.pipeline);
  command.get_option("--size")->default_str(kDefaultSize);
  add_placement_options(command, args.pipeline);
  command.get_option("--scene")->default_str(kDefaultScene)->description(
      "where jitter and orbit are measured: a built-in scene's name or a scene file");
  command.get_option("--view")->default_str(kDefaultView)->description(
      "the view of SCENE (--scene and --view replace both defaults)");
  add_count(command, "--frames", args.settings.frames, 2, kMaxStabilityFrames,
            "frames of jitter (at Halton(2,3) sub-pixel offsets) and of orbit (turned 0.25 degrees each about the "
            "view's target)");
  args.settings.rays = kDefaultRays;
  add_count(command, "--rays", args.settings.rays, 1, kMaxReferenceRays, "reference rays per pixel");
  add_list<float>(command, "--radii", "R,R,...", args.radii,
                  [](const std::string& text) { return parse_positive("--radii", text); },
                  "the radius case's radii in metres, at forge/front")
      ->default_str(radii_text(kDefaultCaseRadii));
  command.add_flag("--no-report", args.no_report, "skips the charts");
  add_backend_options(command, args.pipeline.context);
}

// The declared defaults of the options not given.
void apply_defaults(StabilityArgs& args, const CLI::App& command) {
  if (command.count("--size") == 0) args.pipeline.add_size(kDefaultSize);
  if (command.count("--scene") + command.count("--view") > 0) return;
  args.pipeline.add_scene(kDefaultScene);
  args.pipeline.view = kDefaultView;
}

PipelineConfig load_technique(const StabilityArgs& parsed, const std::filesystem::path& config,
                              const std::vector<std::string>& overrides, const PluginRegistry& plugins) {
  PipelineOptions options = parsed.pipeline;
  options.config = config;
  for (const std::string& change : overrides) options.overrides.push_back({change, override_origin(change)});
  return options.load("stability", plugins);
}

// One frame, to fail at once on a view with nothing to measure rather than after the references.
void require_geometry(const PluginRegistry& plugins, const PipelineConfig& config) {
  PipelineRun run(plugins, config);
  run.render(1);
  const Image depth = reference_request(run, {}, {}).depth;
  for (float z : depth.pixels)
    if (!is_sky(z, run.renderer().camera())) return;
  throw UsageError(config.file.string() + ": the view shows no geometry (scene " + config.scene +
                   "): nothing to measure; give --scene and --view of a view that shows some");
}

void print_summary(const std::vector<TechniqueStability>& techniques) {
  std::printf("%-28s %-16s %9s %9s %9s %9s %9s %9s\n", "config", "plugin", "jitter", "ratio", "calm", "orbit", "ratio",
              "calm");
  for (const TechniqueStability& t : techniques)
    std::printf("%-28s %-16s %9.4f %9.2f %9.4f %9.4f %9.2f %9.4f\n", t.config.c_str(), t.plugin.c_str(),
                t.jitter.flicker.flicker, t.jitter.flicker.ratio, t.jitter.flicker.calm_flicker, t.orbit.flicker.flicker,
                t.orbit.flicker.ratio, t.orbit.flicker.calm_flicker);
}

int report_or_warn(const std::filesystem::path& folder) {
  return announce_script_outcome(run_report_script(folder),
                                 {"the charts", (folder / "charts").string() + "/stability-*.png", "numbers",
                                  folder / "stability.json", "aolab report " + folder.string()});
}

int stability_command(StabilityArgs& parsed, const CLI::App& command) {
  apply_defaults(parsed, command);
  const PluginRegistry plugins = load_plugins_or_warn();
  std::vector<PipelineConfig> techniques;
  for (const std::filesystem::path& config : parsed.configs) {
    techniques.push_back(load_technique(parsed, config, {}, plugins));
    if (!ao_radius(techniques.back()))
      throw UsageError(config.string() + ": no pass has a 'radius' parameter to trace a reference for");
  }
  require_output_folder(parsed.out);
  parsed.settings.cache_dir = ReferenceOptions{}.cache_dir();

  const std::unique_ptr<GlContext> context = create_context(parsed.pipeline.context, 64, 64);
  long total = 0;
  for (const PipelineConfig& technique : techniques) {
    require_geometry(plugins, technique);
    total += stability_steps(technique, parsed.settings, parsed.radii);
  }
  ProgressBar bar("stability of " + std::to_string(techniques.size()) + " techniques");
  long done = 0;
  std::vector<TechniqueStability> results;
  for (const std::filesystem::path& config : parsed.configs) {
    const ConfigLoader load = [&](const std::vector<std::string>& overrides) {
      return load_technique(parsed, config, overrides, plugins);
    };
    results.push_back(measure_stability(plugins, load, parsed.settings, parsed.radii, [&] { bar.update(++done, total); }));
    write_stability_images(parsed.out, results.back());
  }
  bar.finish();
  write_stability_json(parsed.out / "stability.json", results);
  write_stability_csv(parsed.out / "stability.csv", results);
  print_summary(results);
  std::cout << "wrote " << (parsed.out / "stability.json").string() << ", stability.csv and images/\n";
  return parsed.no_report ? 0 : report_or_warn(parsed.out);
}

}  // namespace

Command declare_stability(CLI::App& aolab) {
  return declare_command<StabilityArgs>(
      aolab, "stability",
      "Measures each technique's flicker and failure cases against the ray-traced reference. The reference is traced "
      "for every frame (cached): jitter and orbit at SCENE/NAME, and the failure cases at their own scenes: halo, screen_edge, thin, thin_occluder, "
      "grazing_floor, radius, banding and sky. Writes DIR/stability.json, DIR/stability.csv, DIR/images/ (the worst "
      "frame of each measure beside its reference) and DIR/charts/stability-*.png; see docs/stability.md.",
      declare_stability_options, stability_command);
}

}  // namespace aolab
