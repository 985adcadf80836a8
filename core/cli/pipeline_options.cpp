#include "cli/pipeline_options.hpp"

#include "cli/usage_error.hpp"
#include "plugin/plugin_loader.hpp"
#include "scene/builtin_scenes.hpp"

#include <iostream>

namespace aolab {

namespace {

// --size WxH becomes two overrides, so it is validated like the config itself.
void add_size_overrides(const std::string& text, std::vector<std::string>& overrides) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) throw UsageError("--size expects WIDTHxHEIGHT (e.g. 1280x720), got '" + text + "'");
  overrides.push_back("output.width=" + text.substr(0, x));
  overrides.push_back("output.height=" + text.substr(x + 1));
}

}  // namespace

bool PipelineOptions::parse(const std::string& command, const std::string& arg, ArgumentReader& reader) {
  if (arg == "--size") add_size_overrides(reader.value_of(arg), overrides);
  else if (arg == "--scene") overrides.push_back("scene=" + reader.value_of(arg));
  else if (arg == "--view") view = reader.value_of(arg);
  else if (arg == "--set") overrides.push_back(reader.value_of(arg));
  else if (arg.starts_with("-")) return false;
  else if (config) throw UsageError("'" + command + "' takes one config file, got a second: '" + arg + "'");
  else config = arg;
  return true;
}

PipelineConfig PipelineOptions::load(const std::string& command, const PluginRegistry& plugins) const {
  if (!config) throw UsageError("'" + command + "' needs a config file, e.g. aolab " + command + " configs/alchemy.yaml");
  // --view replaces the config's camera with the view, before any --set, so --set camera.* wins.
  std::vector<std::string> all = overrides;
  if (view) all.insert(all.begin(), "camera={view: " + *view + "}");
  return load_pipeline(*config, all, plugins, builtin_scene_names());
}

PluginRegistry load_plugins_or_warn() {
  PluginRegistry plugins;
  LoadReport report;
  load_plugins(plugin_search_path(), plugins, report);
  for (const std::string& problem : report.problems) std::cerr << "aolab: warning: " << problem << "\n";
  return plugins;
}

}  // namespace aolab
