#include "cli/reference_options.hpp"

#include "cli/command_line.hpp"
#include "cli/progress_bar.hpp"
#include "cli/usage_error.hpp"
#include "io/output_path.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace aolab {

namespace {

// Grey visibility; sky, which has none, in light blue.
Image for_display(const Image& visibility) {
  Image shown{visibility.width, visibility.height, 3, {}};
  shown.pixels.reserve(visibility.pixels.size() * 3);
  for (float value : visibility.pixels) {
    const bool sky = value == kNoGeometry;
    shown.pixels.insert(shown.pixels.end(), {sky ? 0.55f : value, sky ? 0.7f : value, sky ? 0.9f : value});
  }
  return shown;
}

}  // namespace

void add_trace_options(CLI::App& command, ReferenceOptions& options) {
  add_count(command, "--rays", options.rays, 1, kMaxReferenceRays, "cosine-weighted rays per pixel")->group("reference");
  add_parsed<Falloff>(
      command, "--falloff", "F", options.falloff,
      [](const std::string& name) {
        try {
          return parse_falloff(name);
        } catch (const std::invalid_argument& error) {
          throw UsageError(std::string("--falloff: ") + error.what());
        }
      },
      "none, linear, quadratic or smooth: any but none gives obscurance instead of occlusion")
      ->default_str("none")
      ->group("reference");
}

void add_reference_options(CLI::App& command, ReferenceOptions& options) {
  add_trace_options(command, options);
  add_positive(command, "--radius", "R", options.radius, "the rays' length in metres (default: the AO pass's radius)")
      ->group("reference");
  command.add_flag_callback("--no-cache", [&options] { options.cache = false; },
                            "traces anew instead of reading $AOLAB_CACHE_DIR (default ~/.cache/aolab)")
      ->group("reference");
  add_parsed<float>(
      command, "--thickness", "T", options.thickness,
      [](const std::string& text) {
        return text == "infinite" ? std::numeric_limits<float>::infinity() : parse_positive("--thickness", text);
      },
      "the screen-space limit's: a ray is blocked where it passes less than T metres behind the depth surface, or "
      "infinite")
      ->default_str("infinite")
      ->group("reference");
  add_positive(command, "--march-step", "PX", options.march_step_px, "the screen-space limit's march step in pixels")
      ->group("reference");
  add_count(command, "--layers", options.layers, 1, 2,
            "the screen-space limit's depth layers: 2 adds the G-buffer's second layer (needs a finite --thickness)")
      ->group("reference");
}

std::filesystem::path ReferenceOptions::cache_dir() const {
  if (!cache) return {};
  const std::filesystem::path dir = reference_cache_dir();
  if (const std::optional<std::string> problem = folder_problem(dir)) {
    std::cerr << "aolab: warning: the reference cache " << dir.string() << " cannot be written (" << *problem
              << "): tracing without it\n";
    return {};
  }
  return dir;
}

ReferenceSettings ReferenceOptions::settings(const PipelineConfig& config, Occluders occluders) const {
  const std::optional<float> chosen = radius ? radius : ao_radius(config);
  if (!chosen)
    throw UsageError(config.file.string() + ": no pass declares an AO radius (a parameter of role radius); give the reference's with --radius R");
  ReferenceSettings settings{rays, *chosen, falloff, occluders, thickness, march_step_px};
  if (occluders == Occluders::ScreenSpace && layers == 2) {
    if (std::isinf(thickness))
      throw UsageError("--layers 2 needs a finite --thickness: with an infinite one the first layer hides everything "
                       "behind it, and two layers are one");
    const std::optional<float> separation = second_layer_separation(config);
    if (!separation)
      throw UsageError(config.file.string() + ": no pass declares min_separation (the G-buffer's second layer) for --layers 2");
    settings.layers = 2;
    settings.min_separation = *separation;
  }
  return settings;
}

RunReference trace_with_progress(const PipelineRun& run, const ReferenceOptions& options, Occluders occluders) {
  const ReferenceSettings settings = options.settings(run.config(), occluders);
  const std::string name = occluders == Occluders::Scene ? "reference"
                           : settings.layers == 2 ? "two-layer screen-space limit"
                                                  : "screen-space limit";
  const auto start = std::chrono::steady_clock::now();
  ProgressBar bar(name);
  RunReference reference =
      reference_for_run(run, settings, options.cache_dir(), [&](int done, int total) { bar.update(done, total); });
  bar.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int width = reference.depth.width, height = reference.depth.height;
  char summary[256];
  if (reference.from_cache) {
    std::snprintf(summary, sizeof summary, "%s: cache hit, %s", name.c_str(), reference.cache_file.string().c_str());
  } else {
    std::size_t geometry_pixels = 0;
    for (float value : reference.visibility.pixels) geometry_pixels += value != kNoGeometry;
    const double rays = static_cast<double>(geometry_pixels) * settings.rays;
    const double tracing = seconds - reference.bvh_build_seconds;
    std::snprintf(summary, sizeof summary,
                  "%s: %dx%d, %d rays of %g m per pixel, falloff %s: %.1f s (BVH build %.2f s), %.2f M rays/s after it",
                  name.c_str(), width, height, settings.rays, settings.radius,
                  std::string(falloff_name(settings.falloff)).c_str(), seconds, reference.bvh_build_seconds,
                  rays / tracing * 1e-6);
  }
  std::cerr << summary << "\n";
  return reference;
}

void write_reference_files(const std::filesystem::path& folder, const RunReference& reference) {
  write_pfm(folder / "reference.pfm", reference.visibility);
  write_png(folder / "reference.png", for_display(reference.visibility));
  write_pfm(folder / "depth.pfm", reference.depth);
}

}  // namespace aolab
