// The reference of a rendered pipeline: traced for its G-buffer's depth, cached on disk by what
// determines it, and compared with the AO images the pipeline computed.
#pragma once

#include "metrics/error_metrics.hpp"
#include "pipeline/pipeline_run.hpp"
#include "reference/reference_ao.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aolab {

// The world-space radius of the pipeline's AO pass (a wrapper's base counts): the default
// reference radius. Empty when no pass has a `radius` parameter.
std::optional<float> ao_radius(const PipelineConfig& config);

// AOLAB_CACHE_DIR, else $XDG_CACHE_HOME/aolab, else $HOME/.cache/aolab; references under reference/.
std::filesystem::path reference_cache_dir();

struct RunReference {
  ReferenceSettings settings;
  Image visibility;  // kNoGeometry on sky
  Image depth;       // the G-buffer depth it was traced for
  bool from_cache = false;
  std::filesystem::path cache_file;
};

// `run` must have rendered a frame. Looks the reference up in `cache_dir` by a hash of scene
// geometry, camera, size, depth, radius, rays and falloff; traces and stores it on a miss. An
// empty `cache_dir` traces without caching.
RunReference reference_for_run(const PipelineRun& run, const ReferenceSettings& settings,
                               const std::filesystem::path& cache_dir, const ReferenceProgress& progress = {});

// Every computed AO image of the run: 1-channel outputs named "ao", in pass order.
struct AoImage {
  std::string pass;
  std::string slot;
  Image visibility;
};
std::vector<AoImage> ao_images(const PipelineRun& run);

}  // namespace aolab
