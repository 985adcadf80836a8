#include "pipeline/renderer.hpp"

#include "gl/hardware.hpp"
#include "gl/readback.hpp"
#include "pipeline/descriptor_lookup.hpp"
#include "pipeline/foveation_tiles.hpp"
#include "pipeline/timer_ring.hpp"
#include "scene/camera.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <span>
#include <stdexcept>

namespace aolab {

namespace {

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void set_uniform(GLint location, const UniformValue& value) {
  if (location < 0) return;
  std::visit(
      [location](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, int>) glUniform1i(location, v);
        else if constexpr (std::is_same_v<T, float>) glUniform1f(location, v);
        else if constexpr (std::is_same_v<T, glm::ivec2>) glUniform2iv(location, 1, glm::value_ptr(v));
        else if constexpr (std::is_same_v<T, glm::vec2>) glUniform2fv(location, 1, glm::value_ptr(v));
        else if constexpr (std::is_same_v<T, glm::vec3>) glUniform3fv(location, 1, glm::value_ptr(v));
        else if constexpr (std::is_same_v<T, glm::vec4>) glUniform4fv(location, 1, glm::value_ptr(v));
        else glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(v));
      },
      value);
}

int slot_index(const PluginDescriptor& plugin, std::string_view slot) {
  for (std::uint32_t i = 0; i < plugin.output_count; ++i)
    if (plugin.outputs[i].name == slot) return static_cast<int>(i);
  return -1;
}

std::string gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return std::to_string(error);
  }
}

bool any_accumulates_frames(const PipelineConfig& config) {
  return std::any_of(config.passes.begin(), config.passes.end(),
                     [](const PassConfig& pass) { return pass.descriptor->accumulates_frames; });
}

std::uint64_t next_build() {
  static std::uint64_t builds = 0;
  return ++builds;
}

int scaled(int size, float scale) { return std::max(1, static_cast<int>(std::lround(size * scale))); }

bool same_camera(const Camera& a, const Camera& b) {
  return a.view == b.view && a.projection == b.projection && a.near == b.near && a.far == b.far;
}

bool same_params(const ParamValues* a, const ParamValues* b) {
  return a == b || (a && b && a->plugin == b->plugin && a->values == b->values);
}

bool same_texture_shape(const Texture& a, const Texture& b) {
  return a.format == b.format && a.width == b.width && a.height == b.height && a.levels == b.levels;
}

float scale_of(const PipelineConfig& config, int pass) { return config.passes[pass].scale.factor; }

// Whether `consumer`, a pass at the frame's resolution, upsamples `input` itself on reading it:
// the input declares upsampled_on_read and is the pass's only input from a reduced scale.
bool upsamples_on_read(const PipelineConfig& config, const PassGraph::Node& consumer, const PassGraph::Input& input) {
  if (scale_of(config, consumer.pass) != 1.0f || scale_of(config, input.producer) == 1.0f) return false;
  const SlotInfo* slot = find_slot(inputs_of(*config.passes[consumer.pass].descriptor), input.slot);
  if (!slot || !slot->upsampled_on_read) return false;
  return std::count_if(consumer.inputs.begin(), consumer.inputs.end(), [&](const PassGraph::Input& other) {
           return scale_of(config, other.producer) != 1.0f;
         }) == 1;
}

// Whether every frame upsamples the outputs of the scaled pass at `position`: it is the pipeline's
// output, or a pass at the frame's resolution reads it without upsampling it on reading.
bool upsampled_every_frame(const PipelineConfig& config, const PassGraph& graph, std::size_t position) {
  const int pass = graph.nodes[position].pass;
  if (pass == graph.final_pass) return true;
  for (const PassGraph::Node& node : graph.nodes)
    if (scale_of(config, node.pass) == 1.0f)
      for (const PassGraph::Input& input : node.inputs)
        if (input.producer == pass && !upsamples_on_read(config, node, input)) return true;
  return false;
}

}  // namespace

struct Renderer::LivePass {
  PassId id;
  const PluginDescriptor* plugin = nullptr;
  PluginLibrary library;  // open while the pass is alive, even once a reload has replaced it
  PassSetup setup;
  const std::optional<Foveation>* foveation = nullptr;  // the config's, which the viewer may move
  Frame frame;
  Pass* pass = nullptr;
  TimerRing timer;
  bool gl_error_reported = false;  // once per pass, not once per frame
  struct InputSource {
    std::size_t producer;  // a pass before this one
    std::string output;
  };
  std::vector<InputSource> input_sources;  // where each of frame.inputs comes from
  const LivePass* shared = nullptr;        // another renderer's pass whose outputs stand for this one's

  float scale = 1.0f;
  ReducedGeometry* geometry = nullptr;  // a scaled pass's
  bool downsamples = false;             // the first pass at its scale downsamples the geometry each frame
  // A scaled pass's outputs at the frame's resolution: upsampled every frame where a pass reads them
  // so (upsampled_every_frame), else only when the host shows or measures them (outputs()).
  bool upsamples_every_frame = false;
  std::vector<NamedTexture> full_outputs;
  std::optional<int> inspected_after;  // how many frames were rendered when they were last upsampled for the host

  // A pass at the frame's resolution that upsamples an input from a scaled pass on reading it
  // (upsamples_on_read): that pass's geometry, and the input's format.
  struct UpsampledInput {
    const ReducedGeometry* geometry;
    Format format;
  };
  std::optional<UpsampledInput> upsampled_input;

  // What readers at the frame's resolution see.
  const std::vector<NamedTexture>& visible_outputs() const { return scale == 1.0f ? frame.outputs : full_outputs; }

  Texture output(std::string_view slot) const { return shared ? shared->output(slot) : frame.output(slot); }
  Texture visible_output(std::string_view slot) const {
    return shared ? shared->visible_output(slot) : texture_named(visible_outputs(), slot);
  }

  ~LivePass() {
    if (pass) plugin->destroy(pass);
  }
};

const Foveation* Renderer::foveation_of(const LivePass& live) { return *live.foveation ? &**live.foveation : nullptr; }

const Foveation* Renderer::running_foveation() const { return running_ ? foveation_of(*running_) : nullptr; }

class Renderer::Child final : public ChildPass {
 public:
  Child(Renderer& host, const PluginDescriptor& plugin, PluginLibrary library, const ParamValues& params)
      : plugin_(plugin), library_(std::move(library)), params_(params) {
    params_.plugin = &plugin_;
    setup_.name = std::string("child:") + plugin.id;
    setup_.params = &params_;
    for (std::uint32_t i = 0; i < plugin.output_count; ++i) setup_.used_outputs.emplace_back(plugin.outputs[i].name);
    pass_ = plugin.create(host, setup_);
  }
  ~Child() override { plugin_.destroy(pass_); }

  void execute(const Camera& camera, std::span<const NamedTexture> inputs, std::span<const NamedTexture> outputs) override {
    Frame frame;
    frame.camera = &camera;
    frame.params = &params_;
    frame.inputs.assign(inputs.begin(), inputs.end());
    frame.outputs.assign(outputs.begin(), outputs.end());
    frame.width = outputs.front().texture.level_width();
    frame.height = outputs.front().texture.level_height();
    if (frame.width != width_ || frame.height != height_) {
      width_ = frame.width;
      height_ = frame.height;
      pass_->resize(width_, height_);
    }
    pass_->execute(frame);
  }
  const PluginDescriptor& plugin() const override { return plugin_; }

 private:
  const PluginDescriptor& plugin_;
  PluginLibrary library_;
  ParamValues params_;
  PassSetup setup_;
  Pass* pass_ = nullptr;
  int width_ = 0, height_ = 0;
};

Renderer::Renderer(const PipelineConfig& config, const PluginRegistry& plugins, const LoadedScene& scene,
                   ProgramCache& programs)
    : build_(next_build()), config_(config), plugins_(plugins), programs_(programs), scene_(scene.scene),
      scene_hash_(scene.content_hash),
      enlarged_(aolab::enlarged_frame(config.width, config.height, config.guard_band)),
      visible_camera_(make_camera(config.camera, config.width, config.height)),
      camera_(widen_for_guard_band(visible_camera_, enlarged_)), previous_camera_(camera_),
      accumulates_frames_(any_accumulates_frames(config)) {
  timings_.clock = current_renderer_is_hardware() ? TimingClock::Gpu : TimingClock::Wall;
  glCreateVertexArrays(1, &empty_vertex_array_);
  glCreateBuffers(1, &tile_buffer_);
  glCreateVertexArrays(1, &tile_vertex_array_);
  glVertexArrayVertexBuffer(tile_vertex_array_, 0, tile_buffer_, 0, sizeof(glm::vec2));
  glEnableVertexArrayAttrib(tile_vertex_array_, 0);
  glVertexArrayAttribFormat(tile_vertex_array_, 0, 2, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(tile_vertex_array_, 0, 0);
  create_live_passes(build_pass_graph(config));
}

Renderer::~Renderer() {
  passes_.clear();  // plugins release their resources while the GL objects they use still exist
  glDeleteVertexArrays(1, &empty_vertex_array_);
  glDeleteVertexArrays(1, &tile_vertex_array_);
  glDeleteBuffers(1, &tile_buffer_);
}

void Renderer::create_live_passes(const PassGraph& graph) {
  for (std::size_t position = 0; position < graph.nodes.size(); ++position) {
    const PassGraph::Node& node = graph.nodes[position];
    const PassConfig& pass_config = config_.passes[node.pass];
    auto live = std::make_unique<LivePass>();
    live->id = {passes_.size(), pass_config.name};
    live->scale = pass_config.scale.factor;
    int width = enlarged_.width, height = enlarged_.height;
    running_ = nullptr;  // the geometry's programs are the host's, not the previous pass's
    if (live->scale != 1.0f) {
      live->geometry = &reduced_geometry(graph, live->scale, live->downsamples);
      width = live->geometry->depth().width;
      height = live->geometry->depth().height;
      live->upsamples_every_frame = upsampled_every_frame(config_, graph, position);
    }
    live->plugin = pass_config.descriptor;
    live->library = plugins_.library_of(*live->plugin);
    live->setup = {pass_config.name, &pass_config.params, node.used_outputs, {}, nullptr};
    live->foveation = &pass_config.foveation;
    if (pass_config.base) {
      live->setup.base_plugin = pass_config.base->plugin;
      live->setup.base_params = &pass_config.base->params;
    }
    live->frame = {&camera_, &pass_config.params, width, height, {}, {}};
    for (const std::string& slot : node.used_outputs) {
      const SlotInfo& info = live->plugin->outputs[slot_index(*live->plugin, slot)];
      live->frame.outputs.push_back(
          {slot, pool_.acquire(info.format, scaled(width, info.scale), scaled(height, info.scale))});
    }
    if (live->scale != 1.0f) allocate_full_outputs(*live);
    for (const PassGraph::Input& input : node.inputs)
      if (upsamples_on_read(config_, node, input)) {
        const LivePass& producer = *passes_[graph.position_of(input.producer)];
        live->upsampled_input = {producer.geometry, producer.frame.output(input.output).format};
      }
    for (const PassGraph::Input& input : node.inputs) {
      live->frame.inputs.push_back({input.slot, input_texture(graph, input, *live)});
      live->input_sources.push_back({graph.position_of(input.producer), input.output});
    }
    timings_.passes.push_back(PassTimings{pass_config.name, pass_config.plugin, {}, {}, {}});
    running_ = live.get();
    {
      const ParamReadScope reads(audit_.param_reads());
      live->pass = live->plugin->create(*this, live->setup);
    }
    live->pass->resize(width, height);
    passes_.push_back(std::move(live));
  }
  running_ = nullptr;
}

const Renderer::PassId& Renderer::running() const {
  static const PassId between_passes{static_cast<std::size_t>(-1), "?"};
  return running_ ? running_->id : between_passes;
}

PassTimings& Renderer::timings_of(const LivePass& live) { return timings_.passes[live.id.index]; }

ReducedGeometry& Renderer::reduced_geometry(const PassGraph& graph, float scale, bool& first) {
  std::unique_ptr<ReducedGeometry>& geometry = reduced_[scale];
  first = !geometry;
  if (geometry) return *geometry;
  // Every pass at a scale reads depth and normal from the same outputs of one pass (check_scales),
  // which runs before any of them.
  Texture depth, normal;
  for (const PassGraph::Node& node : graph.nodes) {
    if (scale_of(config_, node.pass) != scale) continue;
    for (const PassGraph::Input& input : node.inputs) {
      if (input.slot != "depth" && input.slot != "normal") continue;  // other producers may not exist yet
      const LivePass& producer = *passes_[graph.position_of(input.producer)];
      (input.slot == "depth" ? depth : normal) = producer.frame.output(input.output);
    }
  }
  geometry = std::make_unique<ReducedGeometry>(*this, scale, depth, normal);
  return *geometry;
}

Texture Renderer::input_texture(const PassGraph& graph, const PassGraph::Input& input, const LivePass& consumer) const {
  const LivePass& producer = *passes_[graph.position_of(input.producer)];
  if (producer.scale == consumer.scale) return producer.frame.output(input.output);
  if (consumer.scale != 1.0f) return input.slot == "depth" ? consumer.geometry->depth() : consumer.geometry->normal();
  if (consumer.upsampled_input) return producer.frame.output(input.output);  // its only scaled input
  return texture_named(producer.full_outputs, input.output);
}

void Renderer::set_camera(const CameraConfig& pose) {
  visible_camera_ = make_camera(pose, config_.width, config_.height);
  camera_ = widen_for_guard_band(visible_camera_, enlarged_);
}

void Renderer::recreate_pass(std::string_view name) {
  const auto live = std::find_if(passes_.begin(), passes_.end(), [&](const auto& p) { return p->id.name == name; });
  if (live == passes_.end()) throw std::out_of_range("no live pass '" + std::string(name) + "'");
  LivePass& pass = **live;
  running_ = &pass;
  // The new instance is made first, so a program that fails to build leaves the old one running.
  Pass* created = pass.plugin->create(*this, pass.setup);
  created->resize(pass.frame.width, pass.frame.height);
  pass.plugin->destroy(pass.pass);
  pass.pass = created;
  running_ = nullptr;
}

void Renderer::render_frame(const Renderer* shared) {
  share_passes_of(shared);
  glFinish();
  const Clock::time_point frame_start = Clock::now();
  for (const auto& pass : passes_) {
    LivePass& live = *pass;
    PassTimings& timings = timings_of(live);
    running_ = &live;
    if (live.shared) {
      timings.wall_ms.push_back(0.0);
      continue;
    }
    const Clock::time_point pass_start = Clock::now();
    live.timer.begin(timings.gl_ms);
    std::optional<ParamReadScope> reads;  // the uniform audit watches the first frame's reads
    if (frame_index_ == 0) reads.emplace(audit_.param_reads());
    execute(live);
    live.timer.end();
    report_gl_error(live);
    glFinish();
    timings.wall_ms.push_back(milliseconds_since(pass_start));
    live.timer.set_wall_ms(timings.wall_ms.back());
  }
  timings_.frame_ms.push_back(milliseconds_since(frame_start));
  previous_camera_ = camera_;
  ++frame_index_;
  inspectable_ = std::exchange(offered_, {});
  running_ = nullptr;
  if (frame_index_ == 1)
    for (const std::string& problem : audit_.problems(programs_)) {
      log(LogLevel::Warning, problem);
      warnings_.push_back(problem);
    }
  for (const auto& live : passes_) live->timer.collect(timings_of(*live).gl_ms, false);
}

// Every pass's inputs follow its producers: to the other renderer's textures where a producer is
// shared this frame, to this one's where not. They are bound anew only when that changes: another
// pass is shared, or the same passes of another renderer (which may lie where a freed one lay).
void Renderer::share_passes_of(const Renderer* shared) {
  if (!reduced_.empty()) return;  // a scaled pass's inputs are its reduced geometry, never shared
  const bool comparable = shared && renders_same_frame_as(*shared);
  bool changed = false;
  shared_passes_.clear();
  for (const std::unique_ptr<LivePass>& live : passes_) {
    const LivePass* match = comparable ? match_in(*live, *shared) : nullptr;
    changed |= live->shared != match;
    live->shared = match;
    if (match) shared_passes_.push_back(live->id.name);
  }
  const std::uint64_t sharing_with = shared_passes_.empty() ? 0 : shared->build_;
  if (!changed && sharing_with == sharing_with_) return;
  sharing_with_ = sharing_with;
  for (const std::unique_ptr<LivePass>& live : passes_)
    for (std::size_t i = 0; i < live->input_sources.size(); ++i) {
      const LivePass::InputSource& source = live->input_sources[i];
      live->frame.inputs[i].texture = passes_[source.producer]->output(source.output);
    }
}

const Renderer::LivePass* Renderer::match_in(const LivePass& mine, const Renderer& other) const {
  for (const std::unique_ptr<LivePass>& theirs : other.passes_)
    if (computes_same(mine, *theirs, other)) return theirs.get();
  return nullptr;
}

// The other renderer's last frame is this one's: scene, camera and size, and no pass whose output
// depends on earlier frames (u_frame, histories).
bool Renderer::renders_same_frame_as(const Renderer& other) const {
  return other.frame_index_ > 0 && !accumulates_frames_ && !other.accumulates_frames_ && reduced_.empty() &&
         other.reduced_.empty() &&
         scene_hash_ == other.scene_hash_ && same_camera(camera_, other.previous_camera_) &&
         enlarged_.width == other.enlarged_.width && enlarged_.height == other.enlarged_.height &&
         enlarged_.band_x == other.enlarged_.band_x && enlarged_.band_y == other.enlarged_.band_y;
}

// Passes before `mine` are already matched: an input is the same when its producer is shared with
// the producer of `theirs`'s input of that slot.
bool Renderer::computes_same(const LivePass& mine, const LivePass& theirs, const Renderer& other) const {
  if (mine.plugin != theirs.plugin || !same_params(mine.setup.params, theirs.setup.params) ||
      mine.setup.base_plugin != theirs.setup.base_plugin || !same_params(mine.setup.base_params, theirs.setup.base_params) ||
      mine.frame.inputs.size() != theirs.frame.inputs.size())
    return false;
  for (std::size_t i = 0; i < mine.frame.inputs.size(); ++i) {
    const auto slot = std::find_if(theirs.frame.inputs.begin(), theirs.frame.inputs.end(),
                                   [&](const NamedTexture& input) { return input.name == mine.frame.inputs[i].name; });
    if (slot == theirs.frame.inputs.end()) return false;
    const LivePass::InputSource& my_source = mine.input_sources[i];
    const LivePass::InputSource& their_source =
        theirs.input_sources[static_cast<std::size_t>(slot - theirs.frame.inputs.begin())];
    if (passes_[my_source.producer]->shared != other.passes_[their_source.producer].get() ||
        my_source.output != their_source.output)
      return false;
  }
  return std::all_of(mine.frame.outputs.begin(), mine.frame.outputs.end(), [&](const NamedTexture& output) {
    const Texture computed = theirs.frame.output(output.name);
    return computed && same_texture_shape(computed, output.texture);
  });
}

void Renderer::execute(LivePass& live) {
  if (live.downsamples) {
    begin_section("downsample");
    live.geometry->downsample(live.frame);
    end_section();
  }
  live.pass->execute(live.frame);
  if (!live.upsamples_every_frame) return;
  begin_section("upsample");
  upsample_full_outputs(live);
  end_section();
}

void Renderer::allocate_full_outputs(LivePass& live) {
  for (const NamedTexture& output : live.frame.outputs) {
    const SlotInfo& info = live.plugin->outputs[slot_index(*live.plugin, output.name)];
    live.full_outputs.push_back(
        {output.name, pool_.acquire(info.format, scaled(enlarged_.width, info.scale), scaled(enlarged_.height, info.scale))});
  }
}

void Renderer::upsample_full_outputs(LivePass& live) const {
  for (std::size_t i = 0; i < live.full_outputs.size(); ++i)
    live.geometry->upsample(live.frame, live.frame.outputs[i].texture, live.full_outputs[i].texture);
}

// A scaled pass's outputs that no pass reads at the frame's resolution are upsampled when shown or
// measured, after the frame and outside its timings: outputs() is const as the images it returns
// are those outputs; upsampling them is how they are read.
void Renderer::upsample_for_inspection(LivePass& live) const {
  if (live.scale == 1.0f || live.upsamples_every_frame || frame_index_ == 0 || live.inspected_after == frame_index_)
    return;
  upsample_full_outputs(live);
  live.inspected_after = frame_index_;
}

void Renderer::wait_for_timers() {
  for (const auto& live : passes_) live->timer.collect(timings_of(*live).gl_ms, true);
}

void Renderer::report_gl_error(LivePass& live) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR || live.gl_error_reported) return;
  live.gl_error_reported = true;
  log(LogLevel::Error, "GL error " + gl_error_name(error) + " in pass '" + live.id.name + "' (plugin " +
                           live.plugin->id + "); reported once");
  while (glGetError() != GL_NO_ERROR) {}
}

std::vector<Renderer::Output> Renderer::outputs() const {
  std::vector<Output> result;
  for (const auto& live : passes_) {
    upsample_for_inspection(*live);
    for (const NamedTexture& output : live->visible_outputs())
      result.push_back({live->id.name, output.name, live->visible_output(output.name)});
  }
  return result;
}

Texture Renderer::final_output() const {
  LivePass& last = *passes_.back();
  upsample_for_inspection(last);
  return last.visible_output(last.visible_outputs().front().name);
}

Image Renderer::read_visible(const Texture& texture) const {
  const PixelRectangle visible = visible_rectangle(enlarged_, texture.width, texture.height);
  return read_texture_region(texture, visible.x, visible.y, visible.width, visible.height);
}

// A pass that upsamples an input on reading it (upsamples_on_read) builds its programs with the
// upsample's defines.
ProgramId Renderer::program(std::string_view fragment_path, const std::vector<std::string>& defines,
                            std::string_view vertex_path) {
  if (!running_ || !running_->upsampled_input) return programs_.get(vertex_path, fragment_path, defines);
  const LivePass::UpsampledInput& input = *running_->upsampled_input;
  std::vector<std::string> all = defines;
  const std::vector<std::string> upsample = input.geometry->upsample_defines(input.format);
  all.insert(all.end(), upsample.begin(), upsample.end());
  return programs_.get(vertex_path, fragment_path, all);
}

GLuint Renderer::bind_targets(const Frame& frame, const std::vector<Texture>& explicit_targets, bool depth_test) {
  std::vector<FramebufferCache::Attachment> colors;
  Texture first;
  if (!explicit_targets.empty()) {
    for (const Texture& target : explicit_targets) colors.push_back({target.id, target.level});
    first = explicit_targets.front();
  } else {
    colors.resize(frame.params->plugin->output_count);
    for (const NamedTexture& output : frame.outputs)
      colors[slot_index(*frame.params->plugin, output.name)] = {output.texture.id, output.texture.level};
    first = frame.outputs.front().texture;
  }
  const GLuint framebuffer = framebuffers_.get(colors, depth_test, first.level_width(), first.level_height());
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, first.level_width(), first.level_height());
  return framebuffer;
}

std::vector<std::string> Renderer::set_standard_uniforms(ProgramId program, const Frame& frame, int target_width,
                                                         int target_height) {
  const Camera& camera = *frame.camera;
  const float proj_scale = static_cast<float>(target_height) / (2.0f * std::tan(camera.fov_y_rad * 0.5f));
  const PixelRectangle visible = visible_rectangle(enlarged_, target_width, target_height);
  std::vector<Uniform> standard = {
      {"u_projection", camera.projection},
      {"u_inv_projection", glm::inverse(camera.projection)},
      {"u_view", camera.view},
      {"u_inv_view", glm::inverse(camera.view)},
      {"u_near", camera.near},
      {"u_far", camera.far},
      {"u_target_size", glm::vec2(target_width, target_height)},
      {"u_proj_scale", proj_scale},
      {"u_prev_view", previous_camera_.view},
      {"u_prev_view_projection", previous_camera_.projection * previous_camera_.view},
      {"u_frame", accumulates_frames_ ? frame_index_ : 0},
      {"u_visible_origin", glm::ivec2(visible.x, visible.y)},
  };
  std::vector<std::string> names;
  for (const Uniform& uniform : standard) {
    set_uniform(programs_.uniform_location(program, uniform.name), uniform.value);
    names.push_back(uniform.name);
  }

  const ParamValues& params = *frame.params;
  for (std::uint32_t i = 0; i < params.plugin->param_count; ++i) {
    const ParamInfo& info = params.plugin->params[i];
    names.push_back(std::string("u_") + info.id);
    const GLint location = programs_.uniform_location(program, names.back());
    if (location < 0) continue;
    const std::vector<double>& value = params.values[i];
    if (info.type == ParamType::Float) {
      glUniform1f(location, static_cast<float>(value.front()));
    } else if (info.type == ParamType::FloatList) {
      const std::vector<float> list(value.begin(), value.end());
      glUniform1fv(location, static_cast<GLsizei>(list.size()), list.data());
    } else {
      glUniform1i(location, static_cast<int>(value.front()));
    }
  }
  return names;
}

void Renderer::record_draw(const Frame& frame, ProgramId program, std::vector<std::string> names) {
  if (frame_index_ > 0) return;
  for (const NamedTexture& input : frame.inputs) names.push_back("u_" + input.name);
  audit_.record_draw(running().name, *frame.params->plugin, program, names);
}

void Renderer::bind_inputs(const Frame& frame, ProgramId program, const std::vector<NamedTexture>& textures,
                           const std::vector<Uniform>& uniforms, std::vector<std::string>& names) {
  GLint unit = 0;
  auto bind_texture = [&](const NamedTexture& texture) {
    const GLint location = programs_.uniform_location(program, "u_" + texture.name);
    if (location < 0) return;
    glBindTextureUnit(static_cast<GLuint>(unit), texture.texture.id);
    glUniform1i(location, unit++);
  };
  for (const NamedTexture& input : frame.inputs) bind_texture(input);
  if (running_ && running_->upsampled_input)
    for (const NamedTexture& geometry : running_->upsampled_input->geometry->upsample_textures()) {
      bind_texture(geometry);
      names.push_back("u_" + geometry.name);
    }
  for (const NamedTexture& extra : textures) bind_texture(extra);
  for (const NamedTexture& extra : textures) names.push_back("u_" + extra.name);
  for (const Uniform& uniform : uniforms) {
    set_uniform(programs_.uniform_location(program, uniform.name), uniform.value);
    names.push_back(uniform.name);
  }
}

void Renderer::fullscreen(const Frame& frame, ProgramId program, const DrawArgs& args) {
  bind_targets(frame, args.targets, false);
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glDisable(GL_DEPTH_TEST);
  if (running_foveation() && programs_.reads(program, "common/foveation.glsl")) {
    draw_foveated(frame, program, args, viewport[2], viewport[3]);
    return;
  }
  use_program(frame, program, args, viewport[2], viewport[3]);
  glBindVertexArray(empty_vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void Renderer::use_program(const Frame& frame, ProgramId program, const DrawArgs& args, int target_width,
                           int target_height) {
  glUseProgram(programs_.gl_program(program));
  std::vector<std::string> names = set_standard_uniforms(program, frame, target_width, target_height);
  bind_inputs(frame, program, args.textures, args.uniforms, names);
  record_draw(frame, program, std::move(names));
}

// Each group of tiles with its count compiled in (pipeline/foveation_tiles.hpp), from one buffer.
void Renderer::draw_foveated(const Frame& frame, ProgramId program, const DrawArgs& args, int target_width,
                             int target_height) {
  const ParamValues& params = *frame.params;
  const int full_count = static_cast<int>(params.values[params.index_of(params.plugin->foveated_count)].front());
  const std::vector<FoveationTiles> groups =
      foveation_tiles(*running_foveation(), *frame.camera, target_width, target_height,
                      visible_rectangle(enlarged_, target_width, target_height), full_count);
  std::vector<glm::vec2> centers;
  for (const FoveationTiles& group : groups) centers.insert(centers.end(), group.centers.begin(), group.centers.end());
  glNamedBufferData(tile_buffer_, static_cast<GLsizeiptr>(centers.size() * sizeof(glm::vec2)), centers.data(),
                    GL_STREAM_DRAW);
  glBindVertexArray(tile_vertex_array_);
  glPointSize(static_cast<float>(kFoveationTileSize));
  GLint first = 0;
  for (const FoveationTiles& group : groups) {
    use_program(frame,
                programs_.variant(program, "common/foveation_tiles.vert", foveated_share_define(group.count, full_count)),
                args, target_width, target_height);
    const auto count = static_cast<GLsizei>(group.centers.size());
    glDrawArrays(GL_POINTS, first, count);
    first += count;
  }
}

void Renderer::draw_scene(const Frame& frame, ProgramId program, const SceneDrawArgs& args) {
  bind_targets(frame, args.targets, true);
  auto clear_target = [&](std::size_t index) {
    const glm::vec4 clear = index < args.clear_colors.size() ? args.clear_colors[index] : glm::vec4(0.0f);
    glClearBufferfv(GL_COLOR, static_cast<GLint>(index), glm::value_ptr(clear));
  };
  if (!args.targets.empty())
    for (std::size_t i = 0; i < args.targets.size(); ++i) clear_target(i);
  else
    for (const NamedTexture& output : frame.outputs)
      clear_target(static_cast<std::size_t>(slot_index(*frame.params->plugin, output.name)));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const float far_depth = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glUseProgram(programs_.gl_program(program));
  std::vector<std::string> names = set_standard_uniforms(program, frame, viewport[2], viewport[3]);
  bind_inputs(frame, program, args.textures, args.uniforms, names);
  names.push_back("u_albedo");
  record_draw(frame, program, std::move(names));
  scene_.draw(programs_.uniform_location(program, "u_albedo"));
  glDisable(GL_DEPTH_TEST);
}

Texture Renderer::history(std::string_view name, Format format, int width, int height) {
  Texture& texture = histories_[{running().index, std::string(name)}];
  if (texture && texture.format == format && texture.width == width && texture.height == height) return texture;
  if (texture) pool_.release(texture);
  texture = pool_.acquire(format, width, height);
  glClearTexImage(texture.id, 0, GL_RGBA, GL_FLOAT, nullptr);
  return texture;
}

void Renderer::copy(const Texture& source, const Texture& target) {
  if (source.level_width() != target.level_width() || source.level_height() != target.level_height() ||
      source.format != target.format)
    throw std::invalid_argument("copy: source and target differ in size or format");
  glCopyImageSubData(source.id, GL_TEXTURE_2D, source.level, 0, 0, 0, target.id, GL_TEXTURE_2D, target.level, 0, 0, 0,
                     source.level_width(), source.level_height(), 1);
}

void Renderer::begin_section(std::string_view name) {
  glFinish();
  open_sections_.emplace_back(std::string(name), Clock::now());
}

void Renderer::end_section() {
  glFinish();
  if (open_sections_.empty()) throw std::logic_error("end_section without begin_section");
  auto [name, start] = open_sections_.back();
  open_sections_.pop_back();
  if (running_) timings_of(*running_).sections_ms[name].push_back(milliseconds_since(start));
}

void Renderer::log(LogLevel level, std::string_view message) {
  static const char* const kLevels[] = {"debug", "info", "warning", "error"};
  if (level == LogLevel::Debug && !std::getenv("AOLAB_DEBUG")) return;
  std::cerr << "aolab: " << kLevels[static_cast<int>(level)] << ": ";
  if (running_) std::cerr << "[" << running_->id.name << "] ";
  std::cerr << message << "\n";
}

void Renderer::inspect(std::string_view name, const Texture& texture) {
  const std::string label = running().name + "/" + std::string(name);
  offered_.push_back(label);
  const auto watched = inspected_.find(label);
  if (watched == inspected_.end()) return;
  Texture& copy = watched->second;
  if (copy.width != texture.level_width() || copy.height != texture.level_height() || copy.format != texture.format) {
    if (copy) pool_.release(copy);
    copy = pool_.acquire(texture.format, texture.level_width(), texture.level_height());
  }
  this->copy(texture, copy);
}

Texture Renderer::inspected(const std::string& label) { return inspected_[label]; }

std::unique_ptr<ChildPass> Renderer::create_child(std::string_view plugin_id, const ParamValues& params) {
  const PluginDescriptor* plugin = plugins_.find(plugin_id);
  if (!plugin) throw std::invalid_argument("create_child: unknown plugin '" + std::string(plugin_id) + "'");
  return std::make_unique<Child>(*this, *plugin, plugins_.library_of(*plugin), params);
}

}  // namespace aolab
