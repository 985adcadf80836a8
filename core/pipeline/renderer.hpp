// Runs a validated, culled pipeline: creates the live passes, allocates only the outputs someone
// reads, and executes and times every pass each frame. It is the Host the plugins talk to.
#pragma once

#include "gl/framebuffer_cache.hpp"
#include "image/image.hpp"
#include "pipeline/guard_band.hpp"
#include "pipeline/loaded_scene.hpp"
#include "pipeline/pass_graph.hpp"
#include "pipeline/pass_timings.hpp"
#include "pipeline/pipeline_config.hpp"
#include "pipeline/reduced_geometry.hpp"
#include "pipeline/target_pool.hpp"
#include "pipeline/uniform_audit.hpp"
#include "scene/camera.hpp"
#include "plugin/plugin_registry.hpp"
#include "scene/gpu_scene.hpp"
#include "shader/program_cache.hpp"

#include <aolab/host.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace aolab {

class Renderer final : public Host {
 public:
  struct Output {
    std::string pass;
    std::string slot;
    Texture texture;
  };

  Renderer(const PipelineConfig& config, const PluginRegistry& plugins, const LoadedScene& scene,
           ProgramCache& programs);
  ~Renderer();

  // Renders a frame. With `shared`, a renderer that has just rendered its own frame of the same
  // scene through the same camera at the same size, each pass that computes what one of its passes
  // computed takes that pass's outputs instead of drawing: the same plugin, parameters and base, on
  // inputs from passes shared the same way, with no output that pass lacked. Neither renderer may
  // accumulate frames. A shared pass's time is 0 ms. The viewer's second pipeline takes the
  // first's G-buffer so.
  void render_frame(const Renderer* shared = nullptr);
  // The passes whose outputs were another renderer's in the last frame.
  const std::vector<std::string>& shared_passes() const { return shared_passes_; }
  // Reads back every pass's GL times still in flight, waiting for them: before the samples are used.
  void wait_for_timers();
  FrameTimings& timings() { return timings_; }
  // The camera of the visible frame; the passes render through it widened by the guard band.
  const Camera& camera() const { return visible_camera_; }
  // The size every pass renders at: the config's with the guard band on each side.
  const EnlargedFrame& enlarged_frame() const { return enlarged_; }
  // Every pass sees the new camera from the next frame on.
  void set_camera(const CameraConfig& pose);
  // Creates pass `name` anew from its (edited) config: programs its parameters compile in are
  // built, others come from the cache; its targets stay. Throws std::out_of_range for no such pass.
  void recreate_pass(std::string_view name);
  // Every computed pass output, in execution order; a scaled pass's at the frame's resolution.
  std::vector<Output> outputs() const;
  Texture final_output() const;         // first output of the final pass
  // The visible frame's part of a texture that covers the enlarged frame (one of outputs(), an
  // inspected image), read back.
  Image read_visible(const Texture& texture) const;
  // The images passes offered to inspect() in the last frame, as "<pass>/<name>"; and a copy of
  // one, made from the next frame on once asked for (empty until then).
  const std::vector<std::string>& inspectable() const { return inspectable_; }
  Texture inspected(const std::string& label);
  // What the first frame's uniform audit found (each line was also logged as a warning).
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::size_t target_bytes() const { return pool_.bytes_allocated() + framebuffers_.depth_bytes(); }

  // Host services
  ProgramId program(std::string_view fragment_path, const std::vector<std::string>& defines,
                    std::string_view vertex_path) override;
  void fullscreen(const Frame& frame, ProgramId program, const DrawArgs& args) override;
  void draw_scene(const Frame& frame, ProgramId program, const SceneDrawArgs& args) override;
  Texture acquire(Format format, int width, int height, int levels) override {
    return pool_.acquire(format, width, height, levels);
  }
  void release(Texture texture) override { pool_.release(texture); }
  Texture history(std::string_view name, Format format, int width, int height) override;
  void copy(const Texture& source, const Texture& target) override;
  void begin_section(std::string_view name) override;
  void end_section() override;
  void log(LogLevel level, std::string_view message) override;
  void inspect(std::string_view name, const Texture& texture) override;
  const PluginDescriptor* find_plugin(std::string_view plugin_id) const override { return plugins_.find(plugin_id); }
  std::unique_ptr<ChildPass> create_child(std::string_view plugin_id, const ParamValues& params) override;

 private:
  // A pass's identity, apart from what is measured of it: its place in execution order and its name.
  struct PassId {
    std::size_t index;
    std::string name;
  };
  struct LivePass;
  class Child;

  // The pass whose code runs now (being created, executed or recreated); "?" between passes.
  const PassId& running() const;
  PassTimings& timings_of(const LivePass& live);

  static const Foveation* foveation_of(const LivePass& live);
  const Foveation* running_foveation() const;  // the running pass's, for its draws' uniforms
  void create_live_passes(const PassGraph& graph);
  void share_passes_of(const Renderer* shared);
  bool renders_same_frame_as(const Renderer& other) const;
  bool computes_same(const LivePass& mine, const LivePass& theirs, const Renderer& other) const;
  // The pass of `other` that computes what `mine` computes; null when none does.
  const LivePass* match_in(const LivePass& mine, const Renderer& other) const;
  // The geometry shared by the passes at `scale`, made for the first of them (`first` is set then).
  ReducedGeometry& reduced_geometry(const PassGraph& graph, float scale, bool& first);
  Texture input_texture(const PassGraph& graph, const PassGraph::Input& input, const LivePass& consumer) const;
  void execute(LivePass& live);
  void allocate_full_outputs(LivePass& live);
  void upsample_full_outputs(LivePass& live) const;
  void upsample_for_inspection(LivePass& live) const;
  void report_gl_error(LivePass& live);
  GLuint bind_targets(const Frame& frame, const std::vector<Texture>& explicit_targets, bool depth_test);
  // Returns the names of the uniforms it sets (whether the program uses them or not).
  std::vector<std::string> set_standard_uniforms(ProgramId program, const Frame& frame, int target_width,
                                                 int target_height);
  // Binds the frame's inputs and `textures` as u_<name> samplers and sets `uniforms`; adds the
  // names of the extra ones to `names`.
  void bind_inputs(const Frame& frame, ProgramId program, const std::vector<NamedTexture>& textures,
                   const std::vector<Uniform>& uniforms, std::vector<std::string>& names);
  void record_draw(const Frame& frame, ProgramId program, std::vector<std::string> names);
  // Binds `program` for a draw of `args` to a target of that size: its uniforms and inputs.
  void use_program(const Frame& frame, ProgramId program, const DrawArgs& args, int target_width, int target_height);
  // A foveated pass's full-screen draw of a program that counts taps: tile by tile.
  void draw_foveated(const Frame& frame, ProgramId program, const DrawArgs& args, int target_width, int target_height);

  const std::uint64_t build_;  // this renderer's number among all made: tells it from one made at its address later
  std::uint64_t sharing_with_ = 0;  // the build whose passes the inputs were last bound to; 0 for none
  const PipelineConfig& config_;
  const PluginRegistry& plugins_;
  ProgramCache& programs_;
  GpuScene scene_;
  std::string scene_hash_;  // of what the scene's draws read, to tell another renderer's scene from this one's
  EnlargedFrame enlarged_;
  Camera visible_camera_;
  Camera camera_;            // the visible one widened to the enlarged frame: what passes see
  Camera previous_camera_;   // the last frame's; this one's until a frame is rendered
  int frame_index_ = 0;      // frames rendered so far
  bool accumulates_frames_;  // some pass reuses earlier frames: u_frame counts them
  TargetPool pool_;
  FramebufferCache framebuffers_;
  GLuint empty_vertex_array_ = 0;
  GLuint tile_vertex_array_ = 0;  // a foveated pass's tiles, from tile_buffer_
  GLuint tile_buffer_ = 0;
  std::map<float, std::unique_ptr<ReducedGeometry>> reduced_;  // by scale, for the scaled passes
  std::vector<std::unique_ptr<LivePass>> passes_;
  std::vector<std::string> shared_passes_;
  FrameTimings timings_;
  const LivePass* running_ = nullptr;  // see running()
  std::vector<std::pair<std::string, std::chrono::steady_clock::time_point>> open_sections_;
  std::vector<std::string> inspectable_, offered_;  // the last frame's, and this frame's so far
  std::map<std::string, Texture> inspected_;         // copies of the images someone looks at
  std::map<std::pair<std::size_t, std::string>, Texture> histories_;  // by pass index and name
  UniformAudit audit_;                               // of the first frame's draws
  std::vector<std::string> warnings_;
};

}  // namespace aolab
