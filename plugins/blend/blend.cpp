// The final image: AO multiplied into the lit scene, or AO alone to see what the technique does.
#include <aolab/host.hpp>

#include <stdexcept>

namespace {

using namespace aolab;

constexpr const char* kModes[] = {"multiply", "ao_only"};

constexpr ParamInfo kParams[] = {
    {"mode", "Mode", ParamType::Enum, 0, 0, 1, "",
     "multiply darkens the lit colour by AO; ao_only shows the AO image itself.", kModes, std::size(kModes)},
};

constexpr SlotInfo kInputs[] = {
    {"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1]."},
    {"color", Format::RGBA8, 1.0f, true, "The lit scene; unused in ao_only mode."},
};
constexpr SlotInfo kOutputs[] = {
    {"color", Format::RGBA16F, 1.0f, false, "The final image."},
};

class Blend final : public FullscreenPass {
 public:
  Blend(Host& host, const PassSetup& setup)
      : FullscreenPass(host, "blend/blend.frag"), ao_only_(setup.params->choice("mode") == "ao_only") {}

  void execute(Frame& frame) override {
    if (!ao_only_ && !frame.input("color"))
      throw std::runtime_error("blend: mode 'multiply' needs the 'color' input wired");
    FullscreenPass::execute(frame);
  }

 private:
  bool ao_only_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "blend",
    .version = "1.0",
    .summary = "Multiplies AO into the lit scene colour, or shows AO alone.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = false,
    .create = create_pass<Blend>, .destroy = destroy_pass};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
