// The G-buffer: linear view depth, view-space normals, albedo and a simply lit colour, each
// written only when some pass reads it.
#include <aolab/host.hpp>

#include <algorithm>
#include <cctype>

namespace {

using namespace aolab;

constexpr SlotInfo kOutputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth in metres (camera far plane on sky)."},
    {"normal", Format::RGBA16F, 1.0f, false, "View-space unit normal facing the camera (zero on sky)."},
    {"albedo", Format::RGBA8, 1.0f, false, "Surface albedo."},
    {"color", Format::RGBA8, 1.0f, false, "Albedo under a sky term and one key light, without AO."},
};

const glm::vec4 kSky{0.62f, 0.72f, 0.84f, 1.0f};

class GBuffer final : public Pass {
 public:
  GBuffer(Host& host, const PassSetup& setup) : host_(host) {
    std::vector<std::string> defines;
    for (const SlotInfo& output : kOutputs)
      if (setup.uses_output(output.name)) defines.push_back(write_define(output.name));
    program_ = host.program("gbuffer/gbuffer.frag", defines, "gbuffer/gbuffer.vert");
  }

  void execute(Frame& frame) override {
    const glm::vec4 clear[] = {glm::vec4(frame.camera->far), glm::vec4(0.0f), kSky, kSky};
    host_.draw_scene(frame, program_, clear);
  }

 private:
  static std::string write_define(std::string name) {
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::toupper(c); });
    return "WRITE_" + name;
  }

  Host& host_;
  ProgramId program_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "gbuffer",
    .version = "1.0",
    .summary = "Rasterizes the scene into linear depth, normals, albedo and a lit colour.",
    .params = nullptr, .param_count = 0,
    .inputs = nullptr, .input_count = 0,
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = false,
    .create = create_pass<GBuffer>, .destroy = destroy_pass};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
