// Separable blur of an AO image: horizontal into a pooled target a quarter as wide, whose texel
// holds four neighbouring pixels' occlusion and depth, then vertical from that one texture into
// the output.
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr const char* kModes[] = {"gaussian", "bilateral"};

constexpr ParamInfo kParams[] = {
    {"mode", "Mode", ParamType::Enum, 0, 0, 1, "", ParamRole::Quality,
     "gaussian blurs everything; bilateral keeps occlusion from crossing depth edges (needs depth).",
     kModes, std::size(kModes)},
    {"radius", "Radius", ParamType::Int, 4, 0, 16, "px", ParamRole::Cost, "Taps on each side of the pixel, per direction."},
    {"sigma", "Sigma", ParamType::Float, 2.0, 0.1, 16.0, "px", ParamRole::Quality, "Standard deviation of the Gaussian."},
    {"depth_tolerance", "Depth tolerance", ParamType::Float, 0.05, 0.001, 1.0, "", ParamRole::Quality,
     "Bilateral only: relative depth difference at which a tap's weight reaches zero."},
};

constexpr SlotInfo kInputs[] = {
    {"ao", Format::R16F, 1.0f, false, "The AO image to blur."},
    {"depth", Format::R32F, 1.0f, true, "Linear view depth; required by the bilateral mode.", {"mode", "bilateral"}},
};
constexpr SlotInfo kOutputs[] = {
    {"ao", Format::R16F, 1.0f, false, "The blurred AO image."},
};

class Blur final : public Pass {
 public:
  Blur(Host& host, const PassSetup& setup)
      : host_(host),
        horizontal_(host.program("blur/horizontal.frag", defines(*setup.params))),
        vertical_(host.program("blur/vertical.frag", defines(*setup.params))) {}

  void execute(Frame& frame) override {
    const Texture source = frame.input("ao");
    // Component c of texel (x, y): pixel 4x + c of row y (blur/packing.glsl).
    const Texture columns = host_.acquire(Format::RGBA32UI, (source.width + 3) / 4, source.height);
    host_.fullscreen(frame, horizontal_, {.targets = {columns}});
    host_.fullscreen(frame, vertical_, {.textures = {{"columns", columns}}});
    host_.release(columns);
  }

 private:
  static std::vector<std::string> defines(const ParamValues& params) {
    std::vector<std::string> result;
    result.push_back(param_define(params, "radius"));
    result.push_back(param_define(params, "sigma"));
    if (params.choice("mode") == "bilateral") result.push_back("BILATERAL");
    return result;
  }

  Host& host_;
  ProgramId horizontal_;
  ProgramId vertical_;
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
