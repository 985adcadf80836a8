#include "pipeline/pipeline_run.hpp"

#include "gl/readback.hpp"
#include "scene/scene_loader.hpp"

#include <stdexcept>

namespace aolab {

PipelineRun::PipelineRun(const PluginRegistry& plugins, PipelineConfig config)
    : config_(std::move(config)),
      scene_(load_scene(config_.scene)),
      programs_(ShaderSearchPath::standard()),
      renderer_(std::make_unique<Renderer>(config_, plugins, scene_, programs_)) {}

void PipelineRun::render(int frames, int warmup_frames) {
  for (int i = 0; i < warmup_frames; ++i) renderer_->render_frame();
  renderer_->timings().clear();
  for (int i = 0; i < frames; ++i) renderer_->render_frame();
}

Image PipelineRun::read(std::string_view pass, std::string_view slot) const {
  for (const Renderer::Output& output : renderer_->outputs())
    if (output.pass == pass && output.slot == slot) return read_texture(output.texture);
  throw std::out_of_range("no computed output '" + std::string(pass) + "." + std::string(slot) + "'");
}

}  // namespace aolab
