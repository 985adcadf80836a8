// Alchemy AO: the HPG 2011 obscurance estimator over depth and normals.
#include <aolab/depth_pyramid.hpp>
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr const char* kNormalSources[] = {"gbuffer", "depth"};

constexpr ParamInfo kParams[] = {
    {"radius", "Radius", ParamType::Float, 1.0, 0.01, 100.0, "m", ParamRole::Radius,
     "World-space radius of the sampled disk: larger finds farther occluders and washes out detail."},
    {"samples", "Samples", ParamType::Int, 16, 1, 64, "", ParamRole::Cost,
     "Taps per pixel: more lowers noise at a linear cost."},
    {"sigma", "Intensity (sigma)", ParamType::Float, 1.0, 0.0, 10.0, "", ParamRole::Intensity,
     "Scales the occlusion sum: higher gives darker AO."},
    {"beta", "Bias (beta)", ParamType::Float, 1e-4, 0.0, 0.1, "m/m", ParamRole::Quality,
     "Depth-proportional bias: too low self-shadows flat surfaces, too high removes occlusion."},
    {"k", "Contrast (k)", ParamType::Float, 1.0, 0.1, 8.0, "", ParamRole::Quality,
     "Exponent on the result: higher deepens dark regions."},
    {"epsilon", "Epsilon", ParamType::Float, 1e-4, 1e-6, 1.0, "m^2", ParamRole::Quality,
     "Guards the division by |v|^2 for taps very close to the shaded point."},
    DepthPyramid::param(),
    {.id = "normal", .label = "Normal", .type = ParamType::Enum, .default_value = 0, .min = 0, .max = 1, .unit = "",
     .role = ParamRole::Quality,
     .doc = "gbuffer reads the normal input; depth takes the face normal from the depth's screen-space derivatives "
            "(as SAO does), so the pass needs no normal image.",
     .choices = kNormalSources, .choice_count = std::size(kNormalSources), .tunable = false},
};

constexpr SlotInfo kInputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth."},
    {"normal", Format::RGBA16F, 1.0f, true, "View-space normals; needed unless normal is depth.", {"normal", "gbuffer"}},
};
constexpr SlotInfo kOutputs[] = {
    {"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1], 1 = unoccluded."},
};

// The sample count is compiled in, so the tap loop unrolls; so are the pyramid's use, the normal's
// source and the contrast k (pow folds away at k = 1).
class Alchemy final : public Pass {
 public:
  Alchemy(Host& host, const PassSetup& setup) : host_(host), pyramid_(host) { program_for(*setup.params); }

  void execute(Frame& frame) override { pyramid_.draw(frame, program_for(*frame.params)); }

 private:
  ProgramId program_for(const ParamValues& params) {
    return host_.program("alchemy/alchemy.frag", DepthPyramid::with_define(params, {param_define(params, "samples"),
                                                                                   param_define(params, "normal"),
                                                                                   param_define(params, "k")}));
  }

  Host& host_;
  DepthPyramid pyramid_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "alchemy",
    .version = "1.0",
    .summary = "Alchemy screen-space ambient obscurance (McGuire et al. 2011).",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,
    .create = create_pass<Alchemy>, .destroy = destroy_pass,
    .foveated_count = "samples"};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
