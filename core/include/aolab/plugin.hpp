// The plugin ABI: what a plugin shared library exports and what the host reads before anything else.
//
// A plugin exports one C symbol, `aolab_plugin_entry`, returning a PluginDescriptor. The descriptor
// is plain data; its first member is the ABI version the plugin was built against, and the host
// refuses any plugin whose version differs from its own before it reads another field.
// Everything the host, the config validator, `aolab plugins` and the docs know of a plugin comes
// from this one declaration.
#pragma once

#include <cstdint>

namespace aolab {

// Bump on any change to this header or to host.hpp that alters layout or behaviour.
inline constexpr std::uint32_t kAbiVersion = 8;

enum class ParamType : std::uint32_t { Float, Int, Bool, Enum, FloatList };

// What a parameter is for, so that tools act on it without knowing its id.
enum class ParamRole : std::uint32_t {
  Quality,    // shapes the estimate: `aolab tune` searches it
  Radius,     // the world-space AO radius (a Float in metres): references are traced at it
  Intensity,  // raising it darkens the AO: `aolab check` tests that darkening is monotone in it
  Cost,       // a sample, step, slice or level count: time against noise; tuned only when named
};

struct ParamInfo {
  const char* id;      // stable: configs and presets refer to it; never rename
  const char* label;   // human name for UIs
  ParamType type;
  double default_value;  // Enum: index into choices; Bool: 0 or 1; FloatList: unused
  double min;            // inclusive; for FloatList it bounds every element
  double max;
  const char* unit;      // "m", "px", "" for none
  ParamRole role;
  const char* doc;       // one sentence: what it changes in the image
  const char* const* choices = nullptr;  // Enum only
  std::uint32_t choice_count = 0;
  const double* default_list = nullptr;  // FloatList only
  std::uint32_t default_list_count = 0;
  // False for a choice of backend or precision (where normals come from, when a pyramid is
  // read), which is no quality parameter: `aolab tune` never searches it, even when named.
  bool tunable = true;
};

// Texture formats of slots and pooled targets. Depth slots carry linear view depth (metres,
// positive) in R32F. RGBA32UI and R32UI hold four or one unsigned integers for data a pass packs
// itself (e.g. packHalf2x16 pairs); shaders sample them as usampler2D.
enum class Format : std::uint32_t { R32F, R16F, RG16F, RGBA8, RGBA16F, RGBA32UI, R32UI };

// A parameter's value that makes an optional input required: the pass reads the input while the
// Enum parameter `param` has the choice `choice` (for a Bool, "true" or "false").
struct ParamCondition {
  const char* param = nullptr;  // null: no condition
  const char* choice = nullptr;
};

struct SlotInfo {
  const char* name;
  Format format;
  float scale;     // size as a fraction of the pipeline's output size
  bool optional;   // inputs only: the pass runs without it
  const char* doc;
  // Optional inputs only: the config validator requires the input wired while this holds.
  ParamCondition required_when = {};
  // Inputs only: the shader reads the input through common/upsample.glsl's
  // full_resolution_at_fragment, so a producer at a reduced `scale` is upsampled inside this pass
  // rather than by a pass of the host's own.
  bool upsampled_on_read = false;
};

class Host;
class Pass;
struct PassSetup;

using CreatePassFn = Pass* (*)(Host& host, const PassSetup& setup);
using DestroyPassFn = void (*)(Pass* pass);

struct PluginDescriptor {
  std::uint32_t abi_version;  // must stay the first member
  const char* id;
  const char* version;
  const char* summary;
  const ParamInfo* params;
  std::uint32_t param_count;
  const SlotInfo* inputs;
  std::uint32_t input_count;
  const SlotInfo* outputs;
  std::uint32_t output_count;
  bool base_technique;  // a wrapper such as MSSAO may run it on inputs of any size
  CreatePassFn create;
  DestroyPassFn destroy;
  // Runs a base technique given by the config's `base:`; the base's required inputs must be
  // inputs of this plugin too, so the wrapper can hand them down.
  bool wraps_base = false;
  // Reuses earlier frames (temporal accumulation): in a pipeline with such a pass the host sets
  // u_frame to the frame index, so the techniques before it vary their noise from frame to frame.
  bool accumulates_frames = false;
  // The Int parameter of role cost whose count a pass's `foveation:` option lowers away from where
  // the viewer looks (its shader's loop runs foveated_count(N) of N, common/foveation.glsl);
  // null for a plugin with no such count, which the validator then refuses `foveation:` on.
  const char* foveated_count = nullptr;
};

using PluginEntryFn = const PluginDescriptor* (*)();
inline constexpr const char* kPluginEntrySymbol = "aolab_plugin_entry";

const char* format_name(Format format);

}  // namespace aolab

// Exports the entry point of a plugin whose descriptor is `descriptor`.
#define AOLAB_PLUGIN(descriptor)                                                          \
  extern "C" __attribute__((visibility("default"))) const ::aolab::PluginDescriptor*      \
  aolab_plugin_entry() {                                                                  \
    return &(descriptor);                                                                 \
  }
