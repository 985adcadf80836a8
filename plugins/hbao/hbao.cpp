// Horizon-based AO (Bavoil & Sainz 2008): per screen direction, the attenuated rise of the horizon
// above the surface's tangent, marched in steps through the depth buffer.
#include <aolab/depth_pyramid.hpp>
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr ParamInfo kParams[] = {
    {"radius", "Radius", ParamType::Float, 0.5, 0.005, 20.0, "m", ParamRole::Radius,
     "World-space reach of the march: taps farther from the point do not count, nearer ones are attenuated by 1 - r^2/R^2."},
    {"directions", "Directions", ParamType::Int, 4, 1, 16, "", ParamRole::Cost,
     "Screen directions per pixel, rotated per pixel: more lowers noise at a linear cost."},
    {"steps", "Steps", ParamType::Int, 4, 1, 16, "", ParamRole::Cost,
     "Taps along each direction, the first jittered per pixel: more finds thinner and nearer occluders."},
    {"angle_bias", "Angle bias", ParamType::Float, 10.0, 0.0, 60.0, "deg", ParamRole::Quality,
     "Angle above the tangent a horizon must rise to occlude: removes self-occlusion of facets, weakens shallow creases."},
    {"intensity", "Intensity", ParamType::Float, 1.0, 0.0, 4.0, "", ParamRole::Intensity,
     "Scales the occlusion: 0 turns AO off, higher darkens."},
    DepthPyramid::param(),
};

constexpr SlotInfo kInputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth."},
    {"normal", Format::RGBA16F, 1.0f, false, "View-space normals (for the tangents)."},
};
constexpr SlotInfo kOutputs[] = {{"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1], 1 = unoccluded."}};

// Directions and steps are compiled in, so the loops unroll.
class Hbao final : public Pass {
 public:
  Hbao(Host& host, const PassSetup& setup) : host_(host), pyramid_(host) { program_for(*setup.params); }

  void execute(Frame& frame) override { pyramid_.draw(frame, program_for(*frame.params)); }

 private:
  ProgramId program_for(const ParamValues& params) {
    return host_.program("hbao/hbao.frag", DepthPyramid::with_define(params, {param_define(params, "directions"),
                                                                             param_define(params, "steps")}));
  }

  Host& host_;
  DepthPyramid pyramid_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "hbao",
    .version = "1.0",
    .summary = "Horizon-based AO (Bavoil & Sainz 2008): attenuated horizon rise above the tangent per direction.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,
    .create = create_pass<Hbao>, .destroy = destroy_pass,
    .foveated_count = "directions"};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
