// The G-buffer: linear view depth, view-space normals, albedo and a simply lit colour, and a second
// depth layer (with its normals) by depth peeling; each written only when some pass reads it.
#include <aolab/host.hpp>

#include <algorithm>
#include <cctype>
#include <iterator>

namespace {

using namespace aolab;

constexpr ParamInfo kParams[] = {
    {"min_separation", "Second layer's separation", ParamType::Float, 0.3, 0.0, 10.0, "m", ParamRole::Quality,
     "How far behind the first surface the second layer starts: it skips what lies nearer (the first "
     "object's own back faces when they are nearer) and shows what is behind."},
};

// The first four are the first layer; depth2 and normal2 the second.
constexpr SlotInfo kOutputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth in metres (camera far plane on sky)."},
    {"normal", Format::RGBA16F, 1.0f, false, "View-space unit normal facing the camera (zero on sky)."},
    {"albedo", Format::RGBA8, 1.0f, false, "Surface albedo."},
    {"color", Format::RGBA8, 1.0f, false, "Albedo under a sky term and one key light, without AO."},
    {"depth2", Format::R32F, 1.0f, false,
     "Linear view depth of the nearest surface more than min_separation behind the first (camera far "
     "plane where there is none)."},
    {"normal2", Format::RGBA16F, 1.0f, false, "View-space unit normal of that surface, facing the camera (zero where none)."},
};
constexpr std::size_t kFirstLayerSlots = 4;

const glm::vec4 kSky{0.62f, 0.72f, 0.84f, 1.0f};

std::string write_define(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::toupper(c); });
  return "WRITE_" + name;
}

class GBuffer final : public Pass {
 public:
  GBuffer(Host& host, const PassSetup& setup)
      : host_(host), second_layer_(setup.uses_output("depth2")), min_separation_(setup.params->real("min_separation")) {
    std::vector<std::string> first, second;
    for (std::size_t i = 0; i < std::size(kOutputs); ++i)
      if (setup.uses_output(kOutputs[i].name)) (i < kFirstLayerSlots ? first : second).push_back(write_define(kOutputs[i].name));
    if (second_layer_ && !setup.uses_output("depth")) first.push_back(write_define("depth"));  // the layer peeled against
    first_program_ = host.program("gbuffer/gbuffer.frag", first, "gbuffer/gbuffer.vert");
    if (second_layer_) second_program_ = host.program("gbuffer/second_layer.frag", second, "gbuffer/gbuffer.vert");
  }

  void execute(Frame& frame) override {
    const float far = frame.camera->far;
    if (!second_layer_) {
      host_.draw_scene(frame, first_program_, {.clear_colors = {glm::vec4(far), glm::vec4(0.0f), kSky, kSky}});
      return;
    }
    // Each layer is a draw of its own into its own targets, timed as a section of this pass.
    const Texture depth = frame.output("depth") ? frame.output("depth") : host_.acquire(Format::R32F, frame.width, frame.height);
    host_.begin_section("first layer");
    host_.draw_scene(frame, first_program_,
                     {.clear_colors = {glm::vec4(far), glm::vec4(0.0f), kSky, kSky},
                      .targets = {depth, frame.output("normal"), frame.output("albedo"), frame.output("color")}});
    host_.end_section();
    host_.begin_section("second layer");
    host_.draw_scene(frame, second_program_,
                     {.clear_colors = {glm::vec4(far), glm::vec4(0.0f)},
                      .textures = {{"first_depth", depth}},
                      .targets = {frame.output("depth2"), frame.output("normal2")},
                      .uniforms = {{"u_separation", min_separation_}}});
    host_.end_section();
    if (!frame.output("depth")) host_.release(depth);
  }

 private:
  Host& host_;
  bool second_layer_;
  float min_separation_;
  ProgramId first_program_;
  ProgramId second_program_ = 0;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "gbuffer",
    .version = "1.1",
    .summary = "Rasterizes the scene into linear depth, normals, albedo, a lit colour and a second depth layer.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = nullptr, .input_count = 0,
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = false,
    .create = create_pass<GBuffer>, .destroy = destroy_pass};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
