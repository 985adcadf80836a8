// A test technique whose output is the tap count common/foveation.glsl gives each pixel: what a
// technique's loop would run of `taps`, so the tests read the count by eccentricity directly.
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr ParamInfo kParams[] = {
    {"taps", "Taps", ParamType::Int, 16, 1, 64, "", ParamRole::Cost, "The full count."},
};
constexpr SlotInfo kOutputs[] = {{"count", Format::R32F, 1.0f, false, "The pixel's tap count."}};

Pass* create_tap_count(Host& host, const PassSetup& setup) {
  return new FullscreenPass(host, "tap_count/tap_count.frag", {param_define(*setup.params, "taps")});
}

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "tap_count",
    .version = "1.0",
    .summary = "Test pass writing each pixel's foveated tap count.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = nullptr, .input_count = 0,
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = false,
    .create = create_tap_count, .destroy = destroy_pass,
    .foveated_count = "taps"};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
