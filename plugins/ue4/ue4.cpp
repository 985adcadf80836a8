// UE4-style AO: horizon-based with mirrored direction pairs over depth and normals; the angle left
// open between the two horizons of each pair gives its visibility. No paper describes Unreal's
// shader; docs/techniques/ue4.md states exactly the estimator implemented here.
#include <aolab/depth_pyramid.hpp>
#include <aolab/host.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using namespace aolab;

constexpr ParamInfo kParams[] = {
    {"radius", "Radius", ParamType::Float, 0.05, 0.005, 20.0, "m", ParamRole::Radius,
     "World-space reach of the horizon search (taps farther from the point do not count): larger darkens whole floors."},
    {"samples", "Samples", ParamType::Int, 8, 2, 64, "", ParamRole::Cost,
     "Depth taps per pixel, as samples / (2 steps) mirrored direction pairs (rounded down, at least one)."},
    {"steps", "Steps", ParamType::Int, 2, 1, 4, "", ParamRole::Cost,
     "Taps per side of each direction pair: more finds horizons behind closer ones, fewer pairs for the same samples."},
    {"intensity", "Intensity", ParamType::Float, 1.0, 0.0, 4.0, "", ParamRole::Intensity,
     "Scales the occlusion, 1 - (1 - AO^power) * intensity: 0 turns AO off, higher darkens."},
    {"power", "Power (contrast)", ParamType::Float, 1.0, 0.1, 8.0, "", ParamRole::Quality,
     "Exponent on the raw visibility: higher deepens dark regions more than light ones."},
    {"bias", "Bias", ParamType::Float, 0.1, 0.0, 0.5, "", ParamRole::Quality,
     "Sine of the angle above the tangent a tap must rise to occlude: removes self-occlusion of facets, weakens shallow creases."},
    {"jitter", "Step jitter", ParamType::Bool, 1, 0, 1, "", ParamRole::Quality,
     "Offsets the step distances per pixel: on trades the contour bands of fixed steps for noise a blur removes."},
    DepthPyramid::param(),
};

constexpr SlotInfo kInputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth."},
    {"normal", Format::RGBA16F, 1.0f, false, "View-space normals."},
};
constexpr SlotInfo kOutputs[] = {
    {"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1], 1 = unoccluded."},
};

// Pairs and steps are compiled in as constants: llvmpipe runs loops with uniform bounds about 1.7x
// slower than the same loops with constant bounds (16 taps at 960x540: 34 vs 20 ms). The host's
// program cache builds each (pairs, steps) program once, so a parameter change between frames
// needs no new pass.
class Ue4 final : public Pass {
 public:
  Ue4(Host& host, const PassSetup& setup) : host_(host), pyramid_(host) { program_for(*setup.params); }

  void execute(Frame& frame) override { pyramid_.draw(frame, program_for(*frame.params)); }

 private:
  // The shader's sampling scheme (docs/techniques/ue4.md): samples = 2 * pairs * steps taps,
  // rounded down, at least one pair of one step.
  ProgramId program_for(const ParamValues& params) {
    const int samples = params.integer("samples");
    const int steps = std::clamp(std::min(params.integer("steps"), samples / 2), 1, 4);
    const int pairs = std::max(1, samples / (2 * steps));
    return host_.program("ue4/ue4.frag", DepthPyramid::with_define(params, {"PAIRS " + std::to_string(pairs),
                                                                             "STEPS " + std::to_string(steps)}));
  }

  Host& host_;
  DepthPyramid pyramid_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "ue4",
    .version = "1.0",
    .summary = "Unreal Engine 4-style AO: paired-direction horizons over depth and normals.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,
    .create = create_pass<Ue4>, .destroy = destroy_pass,
    .foveated_count = "samples"};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
