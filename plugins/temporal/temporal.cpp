// Temporal accumulation of any AO pass's output: the history, reprojected with the previous
// frame's camera, is kept where its depth agrees and blended with the new frame.
#include <aolab/host.hpp>

namespace {

using namespace aolab;

constexpr ParamInfo kParams[] = {
    {"alpha", "Alpha", ParamType::Float, 0.1, 0.01, 1.0, "", ParamRole::Quality,
     "Weight of the new frame once the history is long: lower is smoother and slower to follow; "
     "until then the frames are averaged equally."},
    {"depth_tolerance", "Depth tolerance", ParamType::Float, 0.02, 0.001, 1.0, "", ParamRole::Quality,
     "Relative depth difference at which a reprojected history texel is rejected as another surface."},
};

constexpr SlotInfo kInputs[] = {
    {"ao", Format::R16F, 1.0f, false, "This frame's AO image."},
    {"depth", Format::R32F, 1.0f, false, "Linear view depth, to reproject and reject the history."},
};
constexpr SlotInfo kOutputs[] = {
    {"ao", Format::R16F, 1.0f, false, "The accumulated AO image."},
};

// Two histories (AO, frames averaged, depth), read and written in turn.
class Temporal final : public Pass {
 public:
  Temporal(Host& host, const PassSetup&) : host_(host), program_(host.program("temporal/temporal.frag")) {}

  void execute(Frame& frame) override {
    const Texture previous = host_.history(kHistories[parity_], Format::RGBA16F, frame.width, frame.height);
    const Texture next = host_.history(kHistories[1 - parity_], Format::RGBA16F, frame.width, frame.height);
    host_.fullscreen(frame, program_,
                     {.textures = {{"history", previous}},
                      .targets = {frame.output("ao"), next},
                      .uniforms = {{"u_has_history", static_cast<int>(has_history_)}}});
    parity_ = 1 - parity_;
    has_history_ = true;
  }

 private:
  static constexpr const char* kHistories[] = {"history 0", "history 1"};

  Host& host_;
  ProgramId program_;
  int parity_ = 0;
  bool has_history_ = false;
};

constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "temporal",
    .version = "1.0",
    .summary = "Temporal accumulation of AO: reprojected history, rejected by depth, blended by alpha.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = false,
    .create = create_pass<Temporal>, .destroy = destroy_pass,
    .accumulates_frames = true};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
