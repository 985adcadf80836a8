// Scalable Ambient Obscurance: depth only, a depth pyramid built each frame, taps on a spiral.
#include <aolab/depth_pyramid.hpp>
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr ParamInfo kParams[] = {
    {"radius", "Radius", ParamType::Float, 10.0, 0.01, 100.0, "m", ParamRole::Radius,
     "World-space radius: occluders farther than this do not count; the pyramid keeps large radii cheap."},
    {"samples", "Samples", ParamType::Int, 8, 1, 64, "", ParamRole::Cost, "Taps per pixel: more lowers noise at a linear cost."},
    {"turns", "Spiral turns", ParamType::Int, 3, 1, 32, "", ParamRole::Quality,
     "Turns of the tap spiral; best coprime with the sample count (3 for 8, 7 for 16)."},
    DepthPyramid::param(5),
    {"sigma", "Intensity (sigma)", ParamType::Float, 1.0, 0.0, 10.0, "", ParamRole::Intensity, "Scales the occlusion sum."},
    {"beta", "Bias (beta)", ParamType::Float, 0.01, 0.0, 1.0, "m", ParamRole::Quality,
     "Height a tap must rise above the tangent plane to occlude: removes self-occlusion on flat surfaces."},
    {"k", "Contrast (k)", ParamType::Float, 1.0, 0.1, 8.0, "", ParamRole::Quality, "Exponent on the result."},
};

constexpr SlotInfo kInputs[] = {{"depth", Format::R32F, 1.0f, false, "Linear view depth."}};
constexpr SlotInfo kOutputs[] = {{"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1], 1 = unoccluded."}};

class Sao final : public Pass {
 public:
  Sao(Host& host, const PassSetup& setup) : host_(host), pyramid_(host) { program_for(*setup.params); }

  void execute(Frame& frame) override { pyramid_.draw(frame, program_for(*frame.params)); }

 private:
  // Samples and turns are compiled in: the tap loop unrolls and the spiral's rotation folds.
  ProgramId program_for(const ParamValues& params) {
    return host_.program("sao/sao.frag", DepthPyramid::with_define(params, {param_define(params, "samples"),
                                                                           param_define(params, "turns")}));
  }

  Host& host_;
  DepthPyramid pyramid_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "sao",
    .version = "1.0",
    .summary = "Scalable ambient obscurance (McGuire, Mara, Luebke 2012): depth only, depth pyramid, spiral taps.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,
    .create = create_pass<Sao>, .destroy = destroy_pass,
    .foveated_count = "samples"};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
