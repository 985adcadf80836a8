#include "bench/report_script.hpp"
#include "cli/commands.hpp"
#include "cli/output_folder.hpp"
#include "cli/progress_bar.hpp"
#include "cli/reference_options.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"
#include "pipeline/config_overrides.hpp"
#include "reference/pixel_geometry.hpp"
#include "reference/run_reference.hpp"
#include "stability/stability_report.hpp"

#include <cstdio>
#include <iostream>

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
  bool report = true;
};

// "0.1,0.3,1": each a radius in metres, greater than 0.
std::vector<float> parse_radii(const std::string& text) {
  std::vector<float> radii;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    radii.push_back(parse_positive("--radii", text.substr(start, comma - start)));
    start = comma + 1;
  }
  return radii;
}

// Options the command gives itself when the user gives none of their kind.
void take_options(PipelineOptions& options, const std::vector<std::string>& args) {
  ArgumentReader reader(args);
  while (!reader.done()) options.parse("stability", reader.next(), reader);
}

StabilityArgs parse_stability_args(std::span<const std::string> args) {
  StabilityArgs parsed;
  parsed.settings.rays = kDefaultRays;
  bool sized = false, placed = false;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--out") parsed.out = reader.value_of(arg);
    else if (arg == "--frames") parsed.settings.frames = parse_count(arg, reader.value_of(arg), 2, kMaxStabilityFrames);
    else if (arg == "--rays") parsed.settings.rays = parse_count(arg, reader.value_of(arg), 1, kMaxReferenceRays);
    else if (arg == "--radii") parsed.radii = parse_radii(reader.value_of(arg));
    else if (arg == "--no-report") parsed.report = false;
    else if (!arg.starts_with("-")) parsed.configs.emplace_back(arg);
    else {
      sized |= arg == "--size";
      placed |= arg == "--scene" || arg == "--view";
      if (!parsed.pipeline.parse("stability", arg, reader)) throw UsageError("unknown option '" + arg + "' for 'stability'");
    }
  }
  if (parsed.configs.empty()) throw UsageError("'stability' needs config files, e.g. aolab stability configs/alchemy.yaml");
  if (!sized) take_options(parsed.pipeline, {"--size", kDefaultSize});
  if (!placed) take_options(parsed.pipeline, {"--scene", "forge", "--view", "front"});
  return parsed;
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

}  // namespace

int stability_command(std::span<const std::string> args) {
  StabilityArgs parsed = parse_stability_args(args);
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
  return parsed.report ? report_or_warn(parsed.out) : 0;
}

}  // namespace aolab
