#include "cli/pipeline_options.hpp"

#include "cli/usage_error.hpp"
#include "io/config_error.hpp"
#include "io/install_layout.hpp"
#include "pipeline/config_overrides.hpp"
#include "plugin/plugin_loader.hpp"
#include "scene/builtin_scenes.hpp"

#include <iostream>

namespace aolab {

namespace {

// `text` as one YAML scalar, whatever it holds: a name on the command line is never YAML syntax.
std::string yaml_quoted(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

// --size WxH becomes two overrides, so it is validated like the config itself.
void add_size_overrides(const std::string& text, std::vector<TypedOverride>& overrides) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) throw UsageError("--size expects WIDTHxHEIGHT (e.g. 1280x720), got '" + text + "'");
  overrides.push_back({"output.width=" + text.substr(0, x), "--size " + text});
  overrides.push_back({"output.height=" + text.substr(x + 1), "--size " + text});
}

// Errors about an override point at the option the user typed, not at the --set it became.
[[noreturn]] void rethrow_at_option(const ConfigError& error, std::span<const TypedOverride> overrides) {
  for (const TypedOverride& change : overrides)
    if (error.location().origin == override_origin(change.text))
      throw ConfigError(SourceLocation{{}, 0, 0, change.option}, error.message());
  throw error;
}

constexpr int kMaxEglDevice = 1023;

}  // namespace

bool parse_backend_option(const std::string& arg, ArgumentReader& reader, ContextRequest& request) {
  if (arg == "--device") {
    request.egl_device = parse_count(arg, reader.value_of(arg), 0, kMaxEglDevice);
    return true;
  }
  if (arg != "--backend") return false;
  const std::string& name = reader.value_of(arg);
  const std::optional<Backend> backend = backend_named(name);
  if (!backend) throw UsageError("--backend expects auto, osmesa, egl or glfw, got '" + name + "'");
  request.backend = *backend;
  return true;
}

bool PipelineOptions::parse(const std::string& command, const std::string& arg, ArgumentReader& reader) {
  if (parse_backend_option(arg, reader, context)) return true;
  if (arg == "--size") add_size_overrides(reader.value_of(arg), overrides);
  else if (arg == "--scene") {
    const std::string& scene = reader.value_of(arg);
    overrides.push_back({"scene=" + yaml_quoted(scene), "--scene " + scene});
  } else if (arg == "--view") view = reader.value_of(arg);
  else if (arg == "--set") {
    const std::string& change = reader.value_of(arg);
    overrides.push_back({change, override_origin(change)});
  }
  else if (arg.starts_with("-")) return false;
  else if (config) throw UsageError("'" + command + "' takes one config file, got a second: '" + arg + "'");
  else config = arg;
  return true;
}

PipelineConfig PipelineOptions::load(const std::string& command, const PluginRegistry& plugins) const {
  if (!config) throw UsageError("'" + command + "' needs a config file, e.g. aolab " + command + " configs/alchemy.yaml");
  // --view replaces the config's camera with the view, before any --set, so --set camera.* wins.
  std::vector<TypedOverride> all = overrides;
  if (view) all.insert(all.begin(), {"camera={view: " + yaml_quoted(*view) + "}", "--view " + *view});
  std::vector<std::string> texts;
  for (const TypedOverride& change : all) texts.push_back(change.text);
  try {
    return load_pipeline(*config, texts, plugins, builtin_scene_names());
  } catch (const ConfigError& error) {
    rethrow_at_option(error, all);
  }
}

PluginRegistry load_plugins_or_warn() {
  PluginRegistry plugins;
  LoadReport report;
  load_plugins(plugin_search_path(), plugins, report);
  for (const std::string& problem : report.problems) std::cerr << "aolab: warning: " << problem << "\n";
  return plugins;
}

}  // namespace aolab
