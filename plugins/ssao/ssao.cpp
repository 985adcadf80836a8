// Classic SSAO (Crytek 2007, as the tutorials teach it): a normal-oriented hemisphere kernel of
// points whose depth is compared with the depth buffer; the baseline a learner has.
#include <aolab/depth_pyramid.hpp>
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr ParamInfo kParams[] = {
    {"radius", "Radius", ParamType::Float, 0.5, 0.005, 20.0, "m", ParamRole::Radius,
     "World-space radius of the kernel hemisphere; the range check fades occluders farther in depth than this."},
    {"samples", "Samples", ParamType::Int, 16, 1, 64, "", ParamRole::Cost, "Kernel points per pixel: more lowers noise at a linear cost."},
    {"bias", "Bias", ParamType::Float, 0.025, 0.0, 1.0, "m", ParamRole::Quality,
     "Depth by which the scene must lie in front of a kernel point to occlude it: removes self-occlusion, "
     "weakens shallow creases."},
    {"intensity", "Intensity", ParamType::Float, 1.0, 0.0, 4.0, "", ParamRole::Intensity,
     "Scales the occluded fraction: 0 turns AO off, higher darkens."},
    DepthPyramid::param(),
};

constexpr SlotInfo kInputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth."},
    {"normal", Format::RGBA16F, 1.0f, false, "View-space normals (to orient the kernel)."},
};
constexpr SlotInfo kOutputs[] = {{"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1], 1 = unoccluded."}};

// The sample count is compiled in: the loop unrolls and the kernel folds into constants.
class Ssao final : public Pass {
 public:
  Ssao(Host& host, const PassSetup& setup) : host_(host), pyramid_(host) { program_for(*setup.params); }

  void execute(Frame& frame) override { pyramid_.draw(frame, program_for(*frame.params)); }

 private:
  ProgramId program_for(const ParamValues& params) {
    return host_.program("ssao/ssao.frag", DepthPyramid::with_define(params, {param_define(params, "samples")}));
  }

  Host& host_;
  DepthPyramid pyramid_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "ssao",
    .version = "1.0",
    .summary = "Classic SSAO (Crytek 2007, the tutorials' version): a normal-oriented hemisphere kernel.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,
    .create = create_pass<Ssao>, .destroy = destroy_pass,
    .foveated_count = "samples"};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
