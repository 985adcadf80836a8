// A plugin built against a future ABI: the host must refuse it before reading anything else.
#include <aolab/plugin.hpp>

namespace {
const aolab::PluginDescriptor kDescriptor{
    .abi_version = aolab::kAbiVersion + 98,
    .id = "wrong_abi",
    .version = "1.0",
    .summary = "Declares an ABI version the host does not speak.",
    .params = nullptr, .param_count = 0,
    .inputs = nullptr, .input_count = 0,
    .outputs = nullptr, .output_count = 0,
    .base_technique = false,
    .create = nullptr, .destroy = nullptr};
}  // namespace

AOLAB_PLUGIN(kDescriptor)
