#include "cli/pipeline_options.hpp"

#include "cli/command_line.hpp"
#include "cli/usage_error.hpp"
#include "io/config_error.hpp"
#include "io/install_layout.hpp"
#include "io/yaml_file.hpp"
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

// Errors about an override point at the option the user typed, not at the --set it became.
[[noreturn]] void rethrow_at_option(const ConfigError& error, std::span<const TypedOverride> overrides) {
  for (const TypedOverride& change : overrides)
    if (error.location().origin == override_origin(change.text))
      throw ConfigError(SourceLocation{{}, 0, 0, change.option}, error.message());
  throw error;
}

constexpr int kMaxEglDevice = 1023;

}  // namespace

// --size WxH becomes two overrides, so it is validated like the config itself.
void PipelineOptions::add_size(const std::string& size) {
  const std::size_t x = size.find('x');
  if (x == std::string::npos) throw UsageError("--size expects WIDTHxHEIGHT (e.g. 1280x720), got '" + size + "'");
  overrides.push_back({"output.width=" + size.substr(0, x), "--size " + size});
  overrides.push_back({"output.height=" + size.substr(x + 1), "--size " + size});
}

void PipelineOptions::add_scene(const std::string& scene) {
  overrides.push_back({"scene=" + yaml_quoted(scene), "--scene " + scene});
}

CLI::Option* add_config_argument(CLI::App& command, PipelineOptions& options) {
  return add_path(command, "config", "CONFIG", options.config, "the pipeline file (YAML), e.g. configs/alchemy.yaml")
      ->required();
}

void add_frame_options(CLI::App& command, PipelineOptions& options) {
  command.add_option_function<std::string>("--size", [&options](const std::string& size) { options.add_size(size); },
                                           "the image size, as output.width and output.height")
      ->type_name("WxH")
      ->trigger_on_parse();
  command
      .add_option_function<std::string>(
          "--set",
          [&options](const std::string& change) { options.overrides.push_back({change, override_origin(change)}); },
          "changes any config value (YAML): output.width=640, camera.eye=[0,2,5], ao.radius=2, ao.plugin=ue4")
      ->type_name("KEY=VALUE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->trigger_on_parse();
}

void add_placement_options(CLI::App& command, PipelineOptions& options) {
  command.add_option_function<std::string>("--scene", [&options](const std::string& scene) { options.add_scene(scene); },
                                           "a built-in scene's name (aolab scenes) or a scene, glTF or OBJ file")
      ->type_name("SCENE")
      ->trigger_on_parse();
  add_parsed<std::optional<std::string>>(command, "--view", "NAME", options.view,
                                         [](const std::string& name) { return name; },
                                         "puts the camera at one of the scene's views (--set camera.* still changes it)");
}

void add_backend_options(CLI::App& command, ContextRequest& context) {
  add_parsed<Backend>(
      command, "--backend", "B", context.backend,
      [](const std::string& name) {
        const std::optional<Backend> backend = backend_named(name);
        if (!backend) throw UsageError("--backend expects auto, osmesa, egl or glfw, got '" + name + "'");
        return *backend;
      },
      "the GL backend: auto (EGL on a hardware device when there is one, else OSMesa), osmesa (llvmpipe), egl or glfw "
      "(a window)")
      ->default_str("auto");
  add_parsed<std::optional<int>>(
      command, "--device", "N", context.egl_device,
      [](const std::string& text) { return parse_count("--device", text, 0, kMaxEglDevice); },
      "takes device N of EGL_EXT_platform_device's list (with --backend egl or auto)");
}

void add_pipeline_options(CLI::App& command, PipelineOptions& options) {
  add_frame_options(command, options);
  add_placement_options(command, options);
  add_backend_options(command, options.context);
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

bool PipelineOptions::gives_camera() const {
  if (view) return true;
  std::vector<std::string> texts;
  for (const TypedOverride& change : overrides) texts.push_back(change.text);
  SourceMap sources(*config);
  YAML::Node tree = read_yaml_file(*config, sources);
  apply_overrides(tree, texts, sources);
  return static_cast<const YAML::Node&>(tree)["camera"].IsDefined();
}

PluginRegistry load_plugins_or_warn() {
  PluginRegistry plugins;
  LoadReport report;
  load_plugins(plugin_search_path(), plugins, report);
  for (const std::string& problem : report.problems) std::cerr << "aolab: warning: " << problem << "\n";
  return plugins;
}

}  // namespace aolab
