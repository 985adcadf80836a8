// A pipeline as its config file describes it, validated against the plugins that will run it.
#pragma once

#include "io/config_error.hpp"
#include "io/source_location.hpp"
#include "pipeline/foveation.hpp"
#include "plugin/plugin_registry.hpp"
#include "scene/camera.hpp"

#include <aolab/host.hpp>

#include <glm/vec3.hpp>

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {

// `slot: pass.output` in a pass's inputs.
struct InputBinding {
  std::string slot;    // an input of the consuming pass's plugin
  std::string pass;    // the producing pass
  std::string output;  // an output of the producing pass's plugin
  SourceLocation location;
};

// The technique a wrapper pass (such as MSSAO) runs inside itself.
struct BaseConfig {
  std::string plugin;
  ParamValues params;
  SourceLocation location;
};

// The fraction of the frame's resolution a pass runs at (pass_scale.hpp).
struct PassScale {
  float factor = 1.0f;      // 1, 0.5 or 0.25
  SourceLocation location;  // of `scale:`, where the config sets it
};

struct PassConfig {
  std::string name;
  std::string plugin;
  const PluginDescriptor* descriptor = nullptr;
  ParamValues params;  // every parameter of the plugin: the config's values over the defaults
  std::vector<InputBinding> inputs;
  std::optional<BaseConfig> base;
  std::optional<Foveation> foveation;
  PassScale scale;
  SourceLocation location;
};

struct PipelineConfig {
  std::filesystem::path file;
  int width = 0;  // of the visible frame
  int height = 0;
  double guard_band = 0;  // fraction of the width and of the height rendered beyond each side
  std::string scene = "default";
  CameraConfig camera;
  std::vector<PassConfig> passes;  // in config order; the last one is the pipeline's output

  // Index into `passes`, or -1.
  int pass_index(std::string_view name) const {
    for (std::size_t i = 0; i < passes.size(); ++i)
      if (passes[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

// Reads `file`, applies `overrides` ("KEY=VALUE", VALUE parsed as YAML, as given to --set) and
// validates the result against `plugins` and `scene_names`. Throws ConfigError for the first
// problem found, located at the file position or the override it comes from.
PipelineConfig load_pipeline(const std::filesystem::path& file, std::span<const std::string> overrides,
                             const PluginRegistry& plugins, std::span<const std::string> scene_names);

}  // namespace aolab
