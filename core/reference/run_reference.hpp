// The reference of a rendered pipeline: traced for its G-buffer's depth, cached on disk by what
// determines it, and compared with the AO images the pipeline computed.
#pragma once

#include "metrics/error_metrics.hpp"
#include "pipeline/pipeline_run.hpp"
#include "reference/reference_ao.hpp"
#include "reference/reference_cache.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aolab {

// The world-space radius of the pipeline's AO pass (a wrapper's base counts): the default
// reference radius. Empty when no pass has a `radius` parameter.
std::optional<float> ao_radius(const PipelineConfig& config);

// The min_separation of the pipeline's G-buffer (the first pass declaring one): the second
// layer's, as depth2 holds it. Empty when no pass declares one.
std::optional<float> second_layer_separation(const PipelineConfig& config);

struct RunReference {
  ReferenceSettings settings;
  Image visibility;  // kNoGeometry on sky
  Image depth;       // the G-buffer depth it was traced for
  bool from_cache = false;
  double bvh_build_seconds = 0;  // 0 when from the cache
  std::filesystem::path cache_file;
};

// All a reference needs of a rendered run, taken on the GL thread so that it can be traced on any.
struct ReferenceRequest {
  Scene scene;
  Camera camera;
  Image depth;  // the G-buffer depth to trace for
  ReferenceSettings settings;
  std::filesystem::path cache_file;  // empty: trace without caching
};

// `run` must have rendered a frame. The cache file is named by a hash of scene geometry, camera,
// size, depth, radius, rays and falloff (and, for the screen-space limit, that it is one, its
// thickness and its march step), in `cache_dir` (empty: no cache).
ReferenceRequest reference_request(const PipelineRun& run, const ReferenceSettings& settings,
                                   const std::filesystem::path& cache_dir);
// Reads the request's cache entry, or traces and stores it on a miss (a bad entry is set aside with
// a warning and counts as one). Needs no GL context.
RunReference resolve_reference(const ReferenceRequest& request, const ReferenceProgress& progress = {});

// resolve_reference(reference_request(...)).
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
