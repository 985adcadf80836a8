// One pipeline, ready to render on the current GL context: its validated config, its scene, its
// programs and the renderer. What `aolab run` and the tests drive.
#pragma once

#include "image/image.hpp"
#include "pipeline/loaded_scene.hpp"
#include "pipeline/pipeline_config.hpp"
#include "pipeline/renderer.hpp"
#include "plugin/plugin_registry.hpp"
#include "shader/program_cache.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace aolab {

// The most frames (measured or warm-up) a run or a sweep asks for: enough for any timing, and a
// typo of 2^31 fails at once instead of rendering without end.
constexpr int kMaxFrames = 100000;

class PipelineRun {
 public:
  // `config` comes from load_pipeline, which validates it before any GL work is done. Needs a
  // current GL context: builds the scene's buffers, the programs and the targets.
  PipelineRun(const PluginRegistry& plugins, PipelineConfig config);

  // Warm-up frames are rendered and their timings dropped; then `frames` measured frames, each
  // followed by `after_frame(i)` (outside the timings).
  void render(int frames, int warmup_frames = 0, const std::function<void(int)>& after_frame = {});  // each at most kMaxFrames

  // Replaces the config and the renderer, keeping the program cache and, when `config` names the
  // same scene, the loaded scene. Throws like the constructor, and then leaves the run as it was.
  void reconfigure(const PluginRegistry& plugins, PipelineConfig config);

  // Loads the scene file again (it was edited) and rebuilds the renderer on it, keeping the config
  // and the camera. Throws like the constructor, and then leaves the run as it was.
  void reload_scene(const PluginRegistry& plugins);

  const PipelineConfig& config() const { return *config_; }
  // Edits that keep the pass graph (the viewer's): the camera, from the next frame on; and the
  // parameters of pass `pass` (its base's with `base`), which re-creates that pass alone. On a
  // ShaderError the pass keeps its old parameters and program, and the error is rethrown.
  void set_camera(const CameraConfig& camera);
  void set_params(std::string_view pass, ParamValues params, bool base = false);
  // Where the viewer looks, in [0, 1]^2 of the visible frame, for every pass with a `foveation:`
  // option, from the next frame on (the viewer's mouse).
  void set_foveation_center(glm::vec2 center);
  const Scene& scene() const { return scene_.scene; }
  Renderer& renderer() { return *renderer_; }
  const Renderer& renderer() const { return *renderer_; }
  ProgramCache& programs() { return programs_; }
  // The output `slot` of pass `pass`; throws when that pass or output was culled.
  Image read(std::string_view pass, std::string_view slot) const;

 private:
  std::unique_ptr<PipelineConfig> config_;  // the renderer refers to it
  LoadedScene scene_;
  ProgramCache programs_;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace aolab
