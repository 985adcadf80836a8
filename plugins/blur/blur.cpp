// Separable blur of an AO image: horizontal into a pooled target, then vertical into the output.
#include <aolab/host.hpp>

#include <stdexcept>

namespace {

using namespace aolab;

constexpr const char* kModes[] = {"gaussian", "bilateral"};

constexpr ParamInfo kParams[] = {
    {"mode", "Mode", ParamType::Enum, 0, 0, 1, "",
     "gaussian blurs everything; bilateral keeps occlusion from crossing depth edges (needs depth).",
     kModes, std::size(kModes)},
    {"radius", "Radius", ParamType::Int, 4, 0, 16, "px", "Taps on each side of the pixel, per direction."},
    {"sigma", "Sigma", ParamType::Float, 2.0, 0.1, 16.0, "px", "Standard deviation of the Gaussian."},
    {"depth_tolerance", "Depth tolerance", ParamType::Float, 0.05, 0.001, 1.0, "",
     "Bilateral only: relative depth difference at which a tap's weight reaches zero."},
};

constexpr SlotInfo kInputs[] = {
    {"ao", Format::R16F, 1.0f, false, "The AO image to blur."},
    {"depth", Format::R32F, 1.0f, true, "Linear view depth; required by the bilateral mode."},
};
constexpr SlotInfo kOutputs[] = {
    {"ao", Format::R16F, 1.0f, false, "The blurred AO image."},
};

class Blur final : public Pass {
 public:
  Blur(Host& host, const PassSetup& setup)
      : host_(host), bilateral_(setup.params->choice("mode") == std::string_view("bilateral")),
        program_(host.program("blur/blur.frag", defines(*setup.params, bilateral_))) {}

  void execute(Frame& frame) override {
    if (bilateral_ && !frame.input("depth"))
      throw std::runtime_error("blur: mode 'bilateral' needs the 'depth' input wired");
    const Texture source = frame.input("ao");
    const Texture horizontal = host_.acquire(Format::R16F, source.width, source.height);
    host_.fullscreen(frame, program_, {.targets = {horizontal}, .uniforms = {{"u_direction", glm::ivec2(1, 0)}}});
    host_.fullscreen(frame, program_, {.textures = {{"ao", horizontal}}, .uniforms = {{"u_direction", glm::ivec2(0, 1)}}});
    host_.release(horizontal);
  }

 private:
  static std::vector<std::string> defines(const ParamValues& params, bool bilateral) {
    std::vector<std::string> result{param_define(params, "radius"), param_define(params, "sigma")};
    if (bilateral) result.push_back("BILATERAL");
    return result;
  }

  Host& host_;
  bool bilateral_;
  ProgramId program_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "blur",
    .version = "1.0",
    .summary = "Separable Gaussian blur of AO, plain or depth-aware (bilateral).",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = false,
    .create = create_pass<Blur>, .destroy = destroy_pass};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
