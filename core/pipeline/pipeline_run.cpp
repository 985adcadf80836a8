#include "pipeline/pipeline_run.hpp"

#include "pipeline/input_wiring.hpp"
#include "scene/scene_loader.hpp"

#include <stdexcept>

namespace aolab {

PipelineRun::PipelineRun(const PluginRegistry& plugins, PipelineConfig config)
    : config_(std::make_unique<PipelineConfig>(std::move(config))),
      scene_(load_scene(config_->scene)),
      programs_(ShaderSearchPath::standard()),
      renderer_(std::make_unique<Renderer>(*config_, plugins, scene_, programs_)) {}

void PipelineRun::reconfigure(const PluginRegistry& plugins, PipelineConfig config) {
  auto next_config = std::make_unique<PipelineConfig>(std::move(config));
  std::optional<LoadedScene> next_scene;
  if (next_config->scene != config_->scene) next_scene.emplace(load_scene(next_config->scene));
  auto next_renderer = std::make_unique<Renderer>(*next_config, plugins, next_scene ? *next_scene : scene_, programs_);
  renderer_ = std::move(next_renderer);  // first: the old renderer refers to the old config
  config_ = std::move(next_config);
  if (next_scene) scene_ = std::move(*next_scene);
}

void PipelineRun::reload_scene(const PluginRegistry& plugins) {
  LoadedScene next_scene(load_scene(config_->scene));
  renderer_ = std::make_unique<Renderer>(*config_, plugins, next_scene, programs_);
  scene_ = std::move(next_scene);
}

void PipelineRun::render(int frames, int warmup_frames, const std::function<void(int)>& after_frame) {
  for (int i = 0; i < warmup_frames; ++i) renderer_->render_frame();
  renderer_->wait_for_timers();
  renderer_->timings().clear();
  for (int i = 0; i < frames; ++i) {
    renderer_->render_frame();
    if (after_frame) after_frame(i);
  }
  renderer_->wait_for_timers();
}

void PipelineRun::set_camera(const CameraConfig& camera) {
  config_->camera = camera;
  renderer_->set_camera(camera);
}

void PipelineRun::set_foveation_center(glm::vec2 center) {
  for (PassConfig& pass : config_->passes)
    if (pass.foveation) pass.foveation->center = center;
}

void PipelineRun::set_params(std::string_view pass, ParamValues params, bool base) {
  const int index = config_->pass_index(pass);
  if (index < 0) throw std::out_of_range("no pass '" + std::string(pass) + "'");
  PassConfig& edited = config_->passes[static_cast<std::size_t>(index)];
  ParamValues& target = base ? edited.base.value().params : edited.params;
  std::swap(target, params);
  try {
    check_wiring(*config_);  // a value may make an input required that is not wired
    renderer_->recreate_pass(pass);
  } catch (...) {
    std::swap(target, params);
    throw;
  }
}

Image PipelineRun::read(std::string_view pass, std::string_view slot) const {
  for (const Renderer::Output& output : renderer_->outputs())
    if (output.pass == pass && output.slot == slot) return renderer_->read_visible(output.texture);
  throw std::out_of_range("no computed output '" + std::string(pass) + "." + std::string(slot) + "'");
}

}  // namespace aolab
