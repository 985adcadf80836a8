// The options every command that renders a pipeline takes: the config file and what changes it.
#pragma once

#include "cli/argument_reader.hpp"
#include "gl/context.hpp"
#include "pipeline/pipeline_config.hpp"
#include "plugin/plugin_registry.hpp"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace aolab {

// An override for load_pipeline and the option the user typed for it: errors point at the option.
struct TypedOverride {
  std::string text;    // "output.width=64"
  std::string option;  // "--size 64x36"
};

// Takes `arg` when it is --backend or --device, which every command that renders accepts.
bool parse_backend_option(const std::string& arg, ArgumentReader& reader, ContextRequest& request);

struct PipelineOptions {
  std::optional<std::filesystem::path> config;
  std::vector<TypedOverride> overrides;  // in the order given
  std::optional<std::string> view;
  ContextRequest context;  // which GL backend renders

  // Takes `arg` when it is the config file, --size, --scene, --view, --set, --backend or --device;
  // false otherwise.
  bool parse(const std::string& command, const std::string& arg, ArgumentReader& reader);
  // The validated pipeline; `command` names the subcommand in usage errors.
  PipelineConfig load(const std::string& command, const PluginRegistry& plugins) const;
};

// Every plugin on the search path; problems with single plugins are printed as warnings.
PluginRegistry load_plugins_or_warn();

}  // namespace aolab
