// A test technique that reads depth and nothing else: a pipeline built on it must not allocate
// or write a normal buffer. Its "AO" darkens with depth so its output is not constant.
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr SlotInfo kInputs[] = {{"depth", Format::R32F, 1.0f, false, "Linear view depth."}};
constexpr SlotInfo kOutputs[] = {{"ao", Format::R16F, 1.0f, false, "exp(-depth / 10)."}};

constexpr char kShader[] = "depth_only/depth_only.frag";

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "depth_only",
    .version = "1.0",
    .summary = "Test technique reading depth only.",
    .params = nullptr, .param_count = 0,
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,
    .create = create_fullscreen_pass<kShader>, .destroy = destroy_pass};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
