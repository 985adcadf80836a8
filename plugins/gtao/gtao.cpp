// Ground-truth AO (Jimenez et al. 2016): per slice, horizons on both sides within the radius and
// the cosine-weighted visible arc between them in closed form; optionally the bent normal.
#include <aolab/depth_pyramid.hpp>
#include <aolab/host.hpp>

#include <string>
#include <utility>
#include <vector>

namespace {

using namespace aolab;

constexpr ParamInfo kParams[] = {
    {"radius", "Radius", ParamType::Float, 0.5, 0.005, 20.0, "m", ParamRole::Radius,
     "World-space reach of the horizon search: occluders farther from the point do not count."},
    {"slices", "Slices", ParamType::Int, 1, 1, 16, "", ParamRole::Cost,
     "Planes through the view vector per pixel, rotated per pixel: more lowers noise at a linear cost."},
    {"steps", "Steps", ParamType::Int, 4, 1, 16, "", ParamRole::Cost,
     "Depth taps on each side of a slice: more finds thinner and nearer occluders; taps = 2 slices steps."},
    DepthPyramid::param(),
    {"falloff", "Falloff", ParamType::Float, 0.0, 0.0, 1.0, "", ParamRole::Quality,
     "Fraction of the radius over which occluders fade out linearly; 0 cuts them off at the radius."},
    {"thickness", "Thickness heuristic", ParamType::Float, 0.0, 0.0, 1.0, "", ParamRole::Quality,
     "How far a lower tap pulls the horizon down: 0 takes the depth buffer as a height field (every "
     "occluder infinitely thick), higher treats occluders as thin."},
    {"layer_thickness", "First layer's thickness", ParamType::Float, 1.0, 0.001, 10.0, "m", ParamRole::Quality,
     "With depth2 wired: how deep a first-layer surface is taken to be where a second one lies behind "
     "it; rays passing farther behind it, in front of the second, are open."},
    {"intensity", "Intensity", ParamType::Float, 1.0, 0.0, 4.0, "", ParamRole::Intensity,
     "Scales the occlusion, 1 - (1 - AO) * intensity: 0 turns AO off, higher darkens."},
};

constexpr SlotInfo kInputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth."},
    {"normal", Format::RGBA16F, 1.0f, false, "View-space normals."},
    {"depth2", Format::R32F, 1.0f, true,
     "Second depth layer (the G-buffer's depth2): when wired, the space between the layers is open and "
     "second-layer surfaces within the radius occlude; read at full resolution."},
};
constexpr SlotInfo kOutputs[] = {
    {"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1], 1 = unoccluded."},
    {"bent_normal", Format::RGBA16F, 1.0f, false,
     "View-space unit bent normal, the mean open direction (zero on sky); computed only when read."},
};

// Slices and steps are compiled in so the loops unroll (llvmpipe stops unrolling past about 24
// taps with uniform bounds), full resolution so that its fetches have a constant level, and
// whether depth2 is wired; the program cache builds each variant once.
class Gtao final : public Pass {
 public:
  Gtao(Host& host, const PassSetup& setup) : host_(host), pyramid_(host) {
    program_for(*setup.params, setup.uses_output("bent_normal"), false);
  }

  // A child run by a wrapper is handed only the outputs it is to write: absent means unread.
  void execute(Frame& frame) override {
    const ProgramId program = program_for(*frame.params, static_cast<bool>(frame.output("bent_normal")),
                                          static_cast<bool>(frame.input("depth2")));
    pyramid_.draw(frame, program);
  }

 private:
  ProgramId program_for(const ParamValues& params, bool bent_normal, bool second_layer) {
    std::vector<std::string> defines{param_define(params, "slices"), param_define(params, "steps")};
    if (bent_normal) defines.emplace_back("WRITE_BENT_NORMAL");
    if (second_layer) defines.emplace_back("SECOND_LAYER");
    return host_.program("gtao/gtao.frag", DepthPyramid::with_define(params, std::move(defines)));
  }

  Host& host_;
  DepthPyramid pyramid_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "gtao",
    .version = "1.0",
    .summary = "Ground-truth AO (Jimenez et al. 2016): cosine-weighted visible arcs between slice horizons.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,
    .create = create_pass<Gtao>, .destroy = destroy_pass,
    .foveated_count = "steps"};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
