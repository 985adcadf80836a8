// The options every command that renders a pipeline takes: the config file and what changes it.
#pragma once

#include "gl/context.hpp"
#include "pipeline/pipeline_config.hpp"
#include "plugin/plugin_registry.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aolab {

// An override for load_pipeline and the option the user typed for it: errors point at the option.
struct TypedOverride {
  std::string text;    // "output.width=64"
  std::string option;  // "--size 64x36"
};

struct PipelineOptions {
  std::optional<std::filesystem::path> config;
  std::vector<TypedOverride> overrides;  // in the order given
  std::optional<std::string> view;
  ContextRequest context;  // which GL backend renders

  void add_size(const std::string& size);    // as --size WxH does
  void add_scene(const std::string& scene);  // as --scene SCENE does
  // The validated pipeline; `command` names the subcommand in usage errors.
  PipelineConfig load(const std::string& command, const PluginRegistry& plugins) const;
  // Whether the config file with the overrides, or --view, gives a camera; else the scene's first
  // view places it. The file must be one that load() reads.
  bool gives_camera() const;
};

// The config file, CONFIG.
CLI::Option* add_config_argument(CLI::App& command, PipelineOptions& options);
// --size and --set, in the order given.
void add_frame_options(CLI::App& command, PipelineOptions& options);
// --scene and --view.
void add_placement_options(CLI::App& command, PipelineOptions& options);
// --backend and --device, which every command that renders headless takes.
void add_backend_options(CLI::App& command, ContextRequest& context);
// --size, --set, --scene, --view, --backend and --device.
void add_pipeline_options(CLI::App& command, PipelineOptions& options);

// Every plugin on the search path; problems with single plugins are printed as warnings.
PluginRegistry load_plugins_or_warn();

}  // namespace aolab
