// How `aolab reference` and `aolab run --reference` trace their ground truth.
#pragma once

#include "cli/pipeline_options.hpp"
#include "reference/run_reference.hpp"

#include <limits>
#include <optional>

namespace aolab {

struct ReferenceOptions {
  int rays = 256;
  std::optional<float> radius;  // default: the pipeline's AO radius
  Falloff falloff = Falloff::None;
  float thickness = std::numeric_limits<float>::infinity();  // the screen-space limit's
  float march_step_px = kDefaultMarchStepPx;
  int layers = 1;  // the screen-space limit's: 2 adds the G-buffer's second layer
  bool cache = true;

  // Throws UsageError without a radius, and for a two-layer limit with an infinite thickness or a
  // pipeline whose passes declare no min_separation (the second layer's is the pipeline's).
  ReferenceSettings settings(const PipelineConfig& config, Occluders occluders = Occluders::Scene) const;
  // The cache folder; empty with --no-cache, or with a warning when the folder cannot be written.
  std::filesystem::path cache_dir() const;
};

// --rays and --falloff, in the group "reference".
void add_trace_options(CLI::App& command, ReferenceOptions& options);
// Those, --radius, --thickness T|infinite, --march-step PX, --layers 1|2 and --no-cache.
void add_reference_options(CLI::App& command, ReferenceOptions& options);

// Traces (or finds in the cache) the reference of a rendered run, with a progress bar on stderr.
RunReference trace_with_progress(const PipelineRun& run, const ReferenceOptions& options,
                                 Occluders occluders = Occluders::Scene);

// DIR/reference.pfm (sky = kNoGeometry), DIR/reference.png (sky in blue) and DIR/depth.pfm.
void write_reference_files(const std::filesystem::path& folder, const RunReference& reference);

}  // namespace aolab
