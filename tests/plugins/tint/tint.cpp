// A test technique built twice, as two versions of one plugin, to test reloading a rebuilt library:
// version 1 outputs strength * gain; version 2 (TINT_V2) drops gain and outputs strength + offset.
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr SlotInfo kInputs[] = {{"depth", Format::R32F, 1.0f, false, "Linear view depth (unread)."}};
constexpr SlotInfo kOutputs[] = {{"ao", Format::R16F, 1.0f, false, "A constant the parameters give."}};

#ifndef TINT_V2
constexpr ParamInfo kParams[] = {
    {"strength", "Strength", ParamType::Float, 0.5, 0.0, 1.0, "", ParamRole::Quality, "The output, before the gain."},
    {"gain", "Gain", ParamType::Float, 1.0, 0.0, 1.0, "", ParamRole::Quality, "Scales the output."}};
constexpr char kShader[] = "tint/tint_v1.frag";
constexpr char kVersion[] = "1.0";
#else
constexpr ParamInfo kParams[] = {
    {"strength", "Strength", ParamType::Float, 0.5, 0.0, 1.0, "", ParamRole::Quality, "The output, before the offset."},
    {"offset", "Offset", ParamType::Float, 0.25, 0.0, 1.0, "", ParamRole::Quality, "Added to the output."}};
constexpr char kShader[] = "tint/tint_v2.frag";
constexpr char kVersion[] = "2.0";
#endif

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "tint",
    .version = kVersion,
    .summary = "Test technique whose output is set by its parameters.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,
    .create = create_fullscreen_pass<kShader>, .destroy = destroy_pass};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
