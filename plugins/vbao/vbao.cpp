// Visibility-bitmask AO (Therrien, Levesque, Gilet 2023): gtao's slices and taps, each tap a surface
// of constant thickness that covers sectors of a 32-bit mask per slice; optionally the bent normal.
#include <aolab/depth_pyramid.hpp>
#include <aolab/host.hpp>

#include <string>
#include <utility>
#include <vector>

namespace {

using namespace aolab;

constexpr const char* kWeightings[] = {"cosine", "uniform"};
constexpr const char* kRoundings[] = {"touched", "half", "covered"};
constexpr const char* kThicknessDirections[] = {"view", "normal"};

constexpr ParamInfo kParams[] = {
    {"radius", "Radius", ParamType::Float, 0.5, 0.005, 20.0, "m", ParamRole::Radius,
     "World-space reach of the taps: occluders farther from the point do not count."},
    {"slices", "Slices", ParamType::Int, 1, 1, 16, "", ParamRole::Cost,
     "Planes through the view vector per pixel, rotated per pixel: more lowers noise at a linear cost."},
    {"steps", "Steps", ParamType::Int, 4, 1, 16, "", ParamRole::Cost,
     "Depth taps on each side of a slice: more finds thinner and nearer occluders; taps = 2 slices steps."},
    DepthPyramid::param(),
    {"thickness", "Thickness", ParamType::Float, 0.2, 0.01, 10.0, "m", ParamRole::Quality,
     "Depth along the view behind each tap that counts as solid: light passes behind thinner occluders; "
     "large takes the depth buffer as a height field."},
    {"thickness_along", "Thickness along", ParamType::Enum, 1, 0, 1, "", ParamRole::Quality,
     "view: every tap is thickness deep along the view ray (the paper's constant thickness); normal: a "
     "slab thickness deep along the tap's own normal, so surfaces seen edge-on (a floor from a wall) are "
     "deeper along the view, at one more fetch per tap.",
     kThicknessDirections, std::size(kThicknessDirections)},
    {"weighting", "Sector weighting", ParamType::Enum, 0, 0, 1, "", ParamRole::Quality,
     "cosine: the 32 sectors hold equal shares of the cosine-weighted slice integral, as the reference "
     "weights directions; uniform: equal angles, the paper's form (no cosine weight).",
     kWeightings, std::size(kWeightings)},
    {"rounding", "Sector rounding", ParamType::Enum, 1, 0, 2, "", ParamRole::Quality,
     "Which sectors a tap's interval sets: touched (any overlap), half (at least half covered) or "
     "covered (wholly inside).",
     kRoundings, std::size(kRoundings)},
    {"intensity", "Intensity", ParamType::Float, 1.0, 0.0, 4.0, "", ParamRole::Intensity,
     "Scales the occlusion, 1 - (1 - AO) * intensity: 0 turns AO off, higher darkens."},
};

constexpr SlotInfo kInputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth."},
    {"normal", Format::RGBA16F, 1.0f, false, "View-space normals."},
    {"depth2", Format::R32F, 1.0f, true,
     "Second depth layer (the G-buffer's depth2): when wired, a tap's second surface within the radius "
     "covers its own sectors, thickness deep, and the space between the layers is open; read at full resolution."},
    {"normal2", Format::RGBA16F, 1.0f, true,
     "The second layer's normals (the G-buffer's normal2): with depth2 and thickness along the normal, "
     "its surfaces' thickness follows them; unwired, it is thickness along the view."},
};
constexpr SlotInfo kOutputs[] = {
    {"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1], 1 = unoccluded."},
    {"bent_normal", Format::RGBA16F, 1.0f, false,
     "View-space unit bent normal, the mean open direction (zero on sky); computed only when read."},
};

// As gtao: slices, steps, full resolution, the variant and whether depth2 (and normal2) are wired
// are compiled in (the loops unroll on llvmpipe), each combination one program built once.
class Vbao final : public Pass {
 public:
  Vbao(Host& host, const PassSetup& setup) : host_(host), pyramid_(host) {
    program_for(*setup.params, setup.uses_output("bent_normal"), false, false);
  }

  // A child run by a wrapper is handed only the outputs it is to write: absent means unread.
  void execute(Frame& frame) override {
    const ProgramId program =
        program_for(*frame.params, static_cast<bool>(frame.output("bent_normal")),
                    static_cast<bool>(frame.input("depth2")), static_cast<bool>(frame.input("normal2")));
    pyramid_.draw(frame, program);
  }

 private:
  ProgramId program_for(const ParamValues& params, bool bent_normal, bool second_layer, bool second_normal) {
    std::vector<std::string> defines{param_define(params, "slices"), param_define(params, "steps")};
    defines.push_back(param_define(params, "rounding"));
    if (params.choice("weighting") == std::string_view("cosine")) defines.emplace_back("COSINE_WEIGHTED");
    if (params.choice("thickness_along") == std::string_view("normal")) defines.emplace_back("THICKNESS_ALONG_NORMAL");
    if (bent_normal) defines.emplace_back("WRITE_BENT_NORMAL");
    if (second_layer) defines.emplace_back("SECOND_LAYER");
    if (second_layer && second_normal) defines.emplace_back("SECOND_LAYER_NORMAL");
    return host_.program("vbao/vbao.frag", DepthPyramid::with_define(params, std::move(defines)));
  }

  Host& host_;
  DepthPyramid pyramid_;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "vbao",
    .version = "1.0",
    .summary = "Visibility-bitmask AO (Therrien et al. 2023): 32 sectors per slice, taps of constant thickness.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,
    .create = create_pass<Vbao>, .destroy = destroy_pass,
    .foveated_count = "steps"};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
