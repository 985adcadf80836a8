// The two sequence measures of `aolab stability`: jitter (the camera shifted by sub-pixel offsets)
// and orbit (the camera turned along a small arc), each against the reference traced for every
// frame (cached).
#pragma once

#include "image/image.hpp"
#include "pipeline/pipeline_run.hpp"
#include "stability/flicker.hpp"

#include <filesystem>
#include <functional>
#include <optional>

namespace aolab {

struct StabilitySettings {
  int frames = 16;                // per sequence, at least 2
  int rays = 64;                  // per reference pixel
  float orbit_step_deg = 0.25f;   // per orbit frame
  std::filesystem::path cache_dir;  // of the references; empty: no cache
  std::optional<float> reference_radius;  // the truth's radius; empty: the AO pass's own
};

// An AO image beside the reference it is measured against (sky kNoGeometry in the reference).
struct FrameImages {
  Image ao;
  Image reference;
};

struct SequenceResult {
  Flicker flicker;
  FrameImages worst;  // the frame furthest from its reference (RMSE over geometry)
};

using StepDone = std::function<void()>;                                     // one frame measured
using RegionOf = std::function<Image(const Image& depth, const Camera& camera)>;  // 1 inside

// `run`'s final AO over `frames` frames at jitter_offset(0 ...), the run's own jitter added. The
// sequence is rendered once before it is measured, so that accumulating techniques are settled.
SequenceResult measure_jitter(PipelineRun& run, const StabilitySettings& settings, const StepDone& step = {});
// Over `frames` frames turned by orbit_step_deg each, the change at each surface point against the
// reference's; only inside `region` (of each frame's depth) when given.
SequenceResult measure_orbit(PipelineRun& run, const StabilitySettings& settings, const StepDone& step = {},
                             const RegionOf& region = {});

// The run's last 1-channel AO output (what the pipeline blends): throws when it computes none.
Image final_ao(const PipelineRun& run);

}  // namespace aolab
