// Host services: everything a plugin's pass needs from the renderer, and the per-frame view of its
// inputs, outputs and parameters. Plugins never create GL objects of their own; they ask for
// programs and targets here, and the host binds parameters and inputs to uniforms by name:
// parameter `radius` -> `uniform float u_radius`, input slot `depth` -> `uniform sampler2D u_depth`.
#pragma once

#include <aolab/plugin.hpp>

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace aolab {

// A texture, or one mip level of it: as a draw target, `level` picks the image written; sampled,
// the whole chain is bound and shaders pick levels with texelFetch.
struct Texture {
  std::uint32_t id = 0;  // GL texture name
  int width = 0;         // of level 0
  int height = 0;
  Format format = Format::RGBA8;
  int levels = 1;
  int level = 0;
  explicit operator bool() const { return id != 0; }

  Texture mip(int index) const {
    Texture view = *this;
    view.level = index;
    return view;
  }
  int level_width() const { return std::max(1, width >> level); }
  int level_height() const { return std::max(1, height >> level); }
};

struct NamedTexture {
  std::string name;
  Texture texture;
};

// The texture of the entry called `name`; none (id 0) when there is no such entry.
inline Texture texture_named(std::span<const NamedTexture> list, std::string_view name) {
  for (const NamedTexture& entry : list)
    if (entry.name == name) return entry.texture;
  return {};
}

struct Camera {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  float fov_y_rad = 1.0f;
  float near = 0.1f;
  float far = 100.0f;
};

// Parameter values of one pass instance, in descriptor order. Scalars (float, int, bool, enum
// index) hold one value; float lists hold any number.
struct ParamValues {
  const PluginDescriptor* plugin = nullptr;
  std::vector<std::vector<double>> values;

  int index_of(std::string_view id) const;  // throws std::out_of_range for an unknown id
  bool has(std::string_view id) const;
  double number(std::string_view id) const { return values[index_of(id)].front(); }
  float real(std::string_view id) const { return static_cast<float>(number(id)); }
  int integer(std::string_view id) const { return static_cast<int>(number(id)); }
  bool flag(std::string_view id) const { return number(id) != 0.0; }
  std::string_view choice(std::string_view id) const;
  const std::vector<double>& list(std::string_view id) const { return values[index_of(id)]; }

  static ParamValues defaults(const PluginDescriptor& plugin);
};

// "ID value" (the id upper-cased), a define that compiles a parameter's value into a program:
// loops over it unroll and weights that depend on it fold into constants, which on llvmpipe
// halves a pass's cost. Each distinct value builds a distinct program, so use it for parameters
// that size loops (sample counts, blur radii), not for ones meant to be dragged continuously.
std::string param_define(const ParamValues& params, std::string_view id);

// What a pass sees when it runs. Outputs that nothing downstream reads are absent, so a pass can
// skip writing them (the G-buffer writes only consumed attachments).
struct Frame {
  const Camera* camera = nullptr;
  const ParamValues* params = nullptr;
  int width = 0;   // size of a scale-1 output of this pass
  int height = 0;
  std::vector<NamedTexture> inputs;
  std::vector<NamedTexture> outputs;

  Texture input(std::string_view name) const { return texture_named(inputs, name); }
  Texture output(std::string_view name) const { return texture_named(outputs, name); }
};

using ProgramId = std::uint32_t;  // stays valid across hot reloads

using UniformValue = std::variant<int, float, glm::ivec2, glm::vec2, glm::vec3, glm::vec4, glm::mat4>;
struct Uniform {
  std::string name;
  UniformValue value;
};

// One full-screen draw. Empty `targets` means the frame's outputs, where output slot i writes
// fragment location i (absent outputs are dropped). The frame's inputs are always bound as
// u_<slot>; `textures` adds more (or rebinds a name). Besides parameters, every draw sets
// u_projection, u_inv_projection, u_view, u_inv_view, u_near, u_far, u_target_size (pixels),
// u_proj_scale (pixels per metre at 1 m from the camera, at the target's resolution), the
// previous frame's camera as u_prev_view and u_prev_view_projection (this frame's on the first),
// u_frame: the frame index where a pass of the pipeline accumulates frames, else 0, and
// u_visible_origin (ivec2): the target pixel where the visible frame starts inside the guard band,
// (0, 0) without one; per-pixel noise keyed on pixel - u_visible_origin stays where it was.
// In a pass with a `foveation:` option, a program that includes common/foveation.glsl is drawn tile
// by tile, each tile with its tap count compiled in (docs/foveation.md).
struct DrawArgs {
  std::vector<NamedTexture> textures = {};
  std::vector<Texture> targets = {};
  std::vector<Uniform> uniforms = {};
};

// One scene draw. Empty `targets` means the frame's outputs, where output slot i writes fragment
// location i; `clear_colors[i]` clears target i (output slot i), zero where absent. Inputs,
// `textures` and `uniforms` are bound as for a full-screen draw: a second geometry pass reads the
// first one's outputs this way (the G-buffer peels its second depth layer against the first).
struct SceneDrawArgs {
  std::vector<glm::vec4> clear_colors = {};
  std::vector<NamedTexture> textures = {};
  std::vector<Texture> targets = {};
  std::vector<Uniform> uniforms = {};
};

struct PassSetup {
  std::string name;  // the pass's name in the pipeline
  const ParamValues* params = nullptr;
  // Which outputs the pipeline consumes; a program can be specialised with these (see defines).
  std::vector<std::string> used_outputs;
  // Wrappers only: the base technique to run, with its validated parameters.
  std::string base_plugin;
  const ParamValues* base_params = nullptr;

  bool uses_output(std::string_view slot) const {
    for (const std::string& used : used_outputs)
      if (used == slot) return true;
    return false;
  }
};

enum class LogLevel { Debug, Info, Warning, Error };

// A plugin instance the host runs on behalf of another pass (how a wrapper runs its base).
class ChildPass {
 public:
  virtual ~ChildPass() = default;
  // Runs the child on the given inputs; the outputs' size is the size it runs at.
  virtual void execute(const Camera& camera, std::span<const NamedTexture> inputs,
                       std::span<const NamedTexture> outputs) = 0;
  virtual const PluginDescriptor& plugin() const = 0;
};

class Host {
 public:
  // Program from files under the shader search path (plugins/<name>/, shaders/). `defines` are
  // added as `#define NAME` lines. Compile errors throw with file:line of the offending source.
  virtual ProgramId program(std::string_view fragment_path, const std::vector<std::string>& defines = {},
                            std::string_view vertex_path = "common/fullscreen.vert") = 0;
  virtual void fullscreen(const Frame& frame, ProgramId program, const DrawArgs& args = {}) = 0;
  // Rasterizes the scene with a less-than depth test on a depth buffer of its own, cleared with the
  // targets. Sets the uniforms a full-screen draw sets and, per mesh, u_albedo.
  virtual void draw_scene(const Frame& frame, ProgramId program, const SceneDrawArgs& args) = 0;

  // Render targets from a pool keyed on format, size and mip levels; release when done.
  virtual Texture acquire(Format format, int width, int height, int levels = 1) = 0;
  virtual void release(Texture texture) = 0;
  // A texture of the calling pass that keeps its contents from frame to frame (temporal history),
  // one per `name`; zero when first made, and made anew (zero) when the format or size changes.
  virtual Texture history(std::string_view name, Format format, int width, int height) = 0;
  // Copies `source.level` into `target.level`; their sizes and formats must match.
  virtual void copy(const Texture& source, const Texture& target) = 0;

  // Sub-timers inside a pass, reported under it in timings.json.
  virtual void begin_section(std::string_view name) = 0;
  virtual void end_section() = 0;

  virtual void log(LogLevel level, std::string_view message) = 0;

  // An intermediate image a viewer may show as "<pass>/<name>" (MSSAO's levels), as it is now:
  // the host copies it only while someone looks at it, so call it freely.
  virtual void inspect(std::string_view name, const Texture& texture) = 0;

  // Another plugin, by id (nullptr if none is loaded), and an instance of it with `params`
  // (whose `plugin` must be that plugin: start from ParamValues::defaults).
  virtual const PluginDescriptor* find_plugin(std::string_view plugin_id) const = 0;
  virtual std::unique_ptr<ChildPass> create_child(std::string_view plugin_id, const ParamValues& params) = 0;

 protected:
  ~Host() = default;
};

// Pass implementations derive from Pass; CreatePassFn/DestroyPassFn come from make_descriptor.
class Pass {
 public:
  virtual ~Pass() = default;
  virtual void resize(int /*width*/, int /*height*/) {}
  virtual void execute(Frame& frame) = 0;
};

template <class PassType>
Pass* create_pass(Host& host, const PassSetup& setup) {
  return new PassType(host, setup);
}
inline void destroy_pass(Pass* pass) { delete pass; }

// Most techniques are one full-screen draw of one fragment shader, with inputs and parameters
// bound by name. Such a plugin needs no class: `.create = create_fullscreen_pass<kShader>`.
class FullscreenPass : public Pass {
 public:
  FullscreenPass(Host& host, std::string_view fragment_path, const std::vector<std::string>& defines = {})
      : host_(host), program_(host.program(fragment_path, defines)) {}
  void execute(Frame& frame) override { host_.fullscreen(frame, program_); }

 protected:
  Host& host_;
  ProgramId program_;
};

template <const char* FragmentPath>
Pass* create_fullscreen_pass(Host& host, const PassSetup&) {
  return new FullscreenPass(host, FragmentPath);
}

}  // namespace aolab
