// The final image: AO multiplied into the lit scene, or AO alone to see what the technique does.
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr const char* kModes[] = {"multiply", "ao_only"};

constexpr ParamInfo kParams[] = {
    {.id = "mode", .label = "Mode", .type = ParamType::Enum, .default_value = 0, .min = 0, .max = 1, .unit = "",
     .role = ParamRole::Quality, .doc = "multiply darkens the lit colour by AO; ao_only shows the AO image itself.",
     .choices = kModes, .choice_count = std::size(kModes), .tunable = false},
};

constexpr SlotInfo kInputs[] = {
    {"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1]; from a pass at a reduced scale, upsampled here.", {}, true},
    {"color", Format::RGBA8, 1.0f, true, "The lit scene; unused in ao_only mode.", {"mode", "multiply"}},
};
constexpr SlotInfo kOutputs[] = {
    {"color", Format::RGBA16F, 1.0f, false, "The final image."},
};

constexpr char kShader[] = "blend/blend.frag";

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "blend",
    .version = "1.0",
    .summary = "Multiplies AO into the lit scene colour, or shows AO alone.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = false,
    .create = create_fullscreen_pass<kShader>, .destroy = destroy_pass};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
