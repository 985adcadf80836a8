// How `aolab reference` and `aolab run --reference` trace their ground truth.
#pragma once

#include "cli/pipeline_options.hpp"
#include "reference/run_reference.hpp"

#include <optional>

namespace aolab {

struct ReferenceOptions {
  int rays = 256;
  std::optional<float> radius;  // default: the pipeline's AO radius
  Falloff falloff = Falloff::None;
  bool cache = true;

  // Takes --rays, --radius, --falloff and --no-cache; false for any other argument.
  bool parse(const std::string& arg, ArgumentReader& reader);
  ReferenceSettings settings(const PipelineConfig& config) const;  // throws UsageError without a radius
  // The cache folder; empty with --no-cache, or with a warning when the folder cannot be written.
  std::filesystem::path cache_dir() const;
};

// Traces (or finds in the cache) the reference of a rendered run, with a progress bar on stderr.
RunReference trace_with_progress(const PipelineRun& run, const ReferenceOptions& options);

// DIR/reference.pfm (sky = kNoGeometry), DIR/reference.png (sky in blue) and DIR/depth.pfm.
void write_reference_files(const std::filesystem::path& folder, const RunReference& reference);

}  // namespace aolab
