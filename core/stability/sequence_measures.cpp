#include "stability/sequence_measures.hpp"

#include "reference/pixel_geometry.hpp"
#include "reference/run_reference.hpp"
#include "stability/camera_motion.hpp"
#include "stability/reprojection.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace aolab {
namespace {

struct Capture {
  Image ao;
  Image depth;
  Image reference;
  Camera camera;
};

float reference_radius(const PipelineRun& run, const StabilitySettings& settings) {
  if (settings.reference_radius) return *settings.reference_radius;
  if (const std::optional<float> radius = ao_radius(run.config())) return *radius;
  throw std::runtime_error(run.config().file.string() + ": no pass has a 'radius' parameter to trace a reference for");
}

Capture capture(PipelineRun& run, const StabilitySettings& settings) {
  run.render(1);
  const ReferenceSettings reference_settings{settings.rays, reference_radius(run, settings), Falloff::None};
  RunReference reference = reference_for_run(run, reference_settings, settings.cache_dir);
  return {final_ao(run), std::move(reference.depth), std::move(reference.visibility), run.renderer().camera()};
}

double rmse_over_geometry(const Capture& frame) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < frame.ao.pixels.size(); ++i)
    if (frame.reference.pixels[i] != kNoGeometry) {
      const double error = std::isfinite(frame.ao.pixels[i]) ? frame.ao.pixels[i] - frame.reference.pixels[i] : 1.0;
      sum += error * error;
      ++count;
    }
  return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

FrameImages worst_of(const std::vector<Capture>& frames) {
  const Capture* worst = &frames.front();
  for (const Capture& frame : frames)
    if (rmse_over_geometry(frame) > rmse_over_geometry(*worst)) worst = &frame;
  return {worst->ao, worst->reference};
}

// Renders the poses once unmeasured, then captures each; the run's camera is restored after.
std::vector<Capture> capture_sequence(PipelineRun& run, const std::vector<CameraConfig>& poses,
                                      const StabilitySettings& settings, const StepDone& step) {
  const CameraConfig original = run.config().camera;
  for (const CameraConfig& pose : poses) {
    run.set_camera(pose);
    run.render(1);
  }
  std::vector<Capture> frames;
  for (const CameraConfig& pose : poses) {
    run.set_camera(pose);
    frames.push_back(capture(run, settings));
    if (step) step();
  }
  run.set_camera(original);
  return frames;
}

}  // namespace

Image final_ao(const PipelineRun& run) {
  std::vector<AoImage> images = ao_images(run);
  if (images.empty()) throw std::runtime_error(run.config().file.string() + ": the pipeline computes no AO image");
  return std::move(images.back().visibility);
}

SequenceResult measure_jitter(PipelineRun& run, const StabilitySettings& settings, const StepDone& step) {
  std::vector<CameraConfig> poses;
  for (int frame = 0; frame < settings.frames; ++frame) {
    CameraConfig pose = run.config().camera;
    pose.jitter_px += jitter_offset(frame);
    poses.push_back(pose);
  }
  const std::vector<Capture> frames = capture_sequence(run, poses, settings, step);
  std::vector<Image> ao, reference, depth;
  for (const Capture& frame : frames) {
    ao.push_back(frame.ao);
    reference.push_back(frame.reference);
    depth.push_back(frame.depth);
  }
  const Image mask = steady_pixels(depth, run.config().camera.far);
  return {jitter_flicker(ao, reference, mask), worst_of(frames)};
}

SequenceResult measure_orbit(PipelineRun& run, const StabilitySettings& settings, const StepDone& step,
                             const RegionOf& region) {
  std::vector<CameraConfig> poses;
  for (int frame = 0; frame < settings.frames; ++frame)
    poses.push_back(orbited(run.config().camera, settings.orbit_step_deg * static_cast<float>(frame)));
  const std::vector<Capture> frames = capture_sequence(run, poses, settings, step);
  ChangeFlicker flicker;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const Capture& now = frames[i];
    const Capture& before = frames[i - 1];
    const CameraFrame now_frame{now.depth, now.camera}, before_frame{before.depth, before.camera};
    const Image mask = region ? region(now.depth, now.camera) : Image{};
    flicker.add(reprojected_change(now.ao, now_frame, before.ao, before_frame),
                reprojected_change(now.reference, now_frame, before.reference, before_frame),
                region ? &mask : nullptr);
  }
  return {flicker.result(), worst_of(frames)};
}

}  // namespace aolab
