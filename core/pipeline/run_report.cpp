#include "pipeline/run_report.hpp"

#include "io/json.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <stdexcept>

namespace aolab {

namespace {

// The median, or nothing (null in JSON, "-" in the table) without a sample: no plausible GL time.
double median_or_nan(const std::vector<double>& samples) { return samples.empty() ? NAN : median(samples); }

std::string median_text(const std::vector<double>& samples) {
  if (samples.empty()) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", median(samples));
  return text;
}

TimingClock other_clock(TimingClock clock) { return clock == TimingClock::Gpu ? TimingClock::Wall : TimingClock::Gpu; }

const char* column_title(TimingClock clock) { return clock == TimingClock::Gpu ? "gl ms" : "wall ms"; }

// Maps an output to [0, 1] for viewing: depth by the farthest geometry, signed data (normals)
// from [-1, 1]; everything else is shown as is.
Image for_display(Image image, Format format, float far) {
  if (format == Format::R32F) {
    float farthest = 0;
    for (float depth : image.pixels)
      if (depth < far) farthest = std::max(farthest, depth);
    for (float& depth : image.pixels) depth = depth < far && farthest > 0 ? depth / farthest : 1.0f;
  } else if (std::any_of(image.pixels.begin(), image.pixels.end(), [](float v) { return v < 0; })) {
    for (float& value : image.pixels) value = value * 0.5f + 0.5f;
  }
  return image;
}

}  // namespace

void write_timings_json(const std::filesystem::path& file, PipelineRun& run, const RunSummary& summary,
                        const Json& accuracy) {
  FrameTimings& timings = run.renderer().timings();
  const PipelineConfig& config = run.config();
  Json json = {{"renderer", summary.renderer},
               {"config", config.file.string()},
               {"scene", config.scene},
               {"width", config.width},
               {"height", config.height},
               {"guard_band", config.guard_band},
               {"rendered_width", run.renderer().enlarged_frame().width},
               {"rendered_height", run.renderer().enlarged_frame().height},
               {"warmup_frames", summary.warmup_frames},
               {"clock", clock_name(timings.clock)},
               {"frames", timings.frame_ms.size()},
               {"frame_wall_ms_median", median(timings.frame_ms)},
               {"host_overhead_ms", timings.host_overhead_ms()},
               {"render_target_bytes", run.renderer().target_bytes()},
               {"passes", Json::array()}};
  for (const PassTimings& pass : timings.passes) {
    Json sections = Json::object();
    for (const auto& [name, samples] : pass.sections_ms) sections[name] = median(samples);
    json["passes"].push_back({{"name", pass.name},
                              {"plugin", pass.plugin},
                              {"primary_ms_median", median_or_nan(pass.samples(timings.clock))},
                              {"wall_ms_median", median(pass.wall_ms)},
                              {"gl_ms_median", median_or_nan(pass.gl_ms)},
                              {"sections", sections}});
  }
  if (!accuracy.is_null()) json["accuracy"] = accuracy;
  write_json_file(file, json);
}

void write_camera_json(const std::filesystem::path& file, const PipelineRun& run) {
  const CameraConfig& settings = run.config().camera;
  const Camera& camera = run.renderer().camera();
  write_json_file(file, {{"width", run.config().width},
                         {"height", run.config().height},
                         {"eye", json_numbers(glm::value_ptr(settings.eye), 3)},
                         {"target", json_numbers(glm::value_ptr(settings.target), 3)},
                         {"up", json_numbers(glm::value_ptr(settings.up), 3)},
                         {"jitter_px", json_numbers(glm::value_ptr(settings.jitter_px), 2)},
                         {"fov_y_deg", settings.fov_y_deg},
                         {"near", camera.near},
                         {"far", camera.far},
                         {"view_column_major", json_numbers(glm::value_ptr(camera.view), 16)},
                         {"projection_column_major", json_numbers(glm::value_ptr(camera.projection), 16)}});
}

void print_timing_table(std::ostream& out, PipelineRun& run, const RunSummary& summary) {
  FrameTimings& timings = run.renderer().timings();
  char line[160];
  out << "renderer: " << summary.renderer << "\n";
  std::snprintf(line, sizeof line, "%d x %d, %zu measured frames after %d warm-up\n", run.config().width,
                run.config().height, timings.frame_ms.size(), summary.warmup_frames);
  out << line;
  if (const EnlargedFrame& enlarged = run.renderer().enlarged_frame(); enlarged.has_band()) {
    std::snprintf(line, sizeof line, "rendered %d x %d: guard band %g, %d x %d px per side\n", enlarged.width,
                  enlarged.height, run.config().guard_band, enlarged.band_x, enlarged.band_y);
    out << line;
  }
  const TimingClock first = timings.clock;
  const TimingClock second = other_clock(first);
  std::snprintf(line, sizeof line, "%-16s %-12s %12s %12s\n", "pass", "plugin", column_title(first),
                column_title(second));
  out << line;
  for (const PassTimings& pass : timings.passes) {
    std::snprintf(line, sizeof line, "%-16s %-12s %12s %12s\n", pass.name.c_str(), pass.plugin.c_str(),
                  median_text(pass.samples(first)).c_str(), median_text(pass.samples(second)).c_str());
    out << line;
    for (const auto& [name, samples] : pass.sections_ms) {
      std::snprintf(line, sizeof line, "  %-27s %12.3f\n", name.c_str(), median(samples));
      out << line;
    }
  }
  const double frame = median(timings.frame_ms);
  const double overhead = timings.host_overhead_ms();
  std::snprintf(line, sizeof line, "%-29s %12.3f\n%-29s %12.3f (%.1f %%)\n%-29s %12.1f MiB\n", "frame (median)", frame,
                "host overhead", overhead, frame > 0 ? 100.0 * overhead / frame : 0.0, "render targets",
                static_cast<double>(run.renderer().target_bytes()) / (1024.0 * 1024.0));
  out << line;
}

void dump_outputs(const std::filesystem::path& folder, PipelineRun& run) {
  for (const Renderer::Output& output : run.renderer().outputs()) {
    const Image image = run.renderer().read_visible(output.texture);
    const std::string stem = output.pass + "." + output.slot;
    write_pfm(folder / (stem + ".pfm"), image);
    write_png(folder / (stem + ".png"), for_display(image, output.texture.format, run.renderer().camera().far));
  }
}

void write_final_png(const std::filesystem::path& file, PipelineRun& run) {
  write_png(file, run.renderer().read_visible(run.renderer().final_output()));
}

}  // namespace aolab
