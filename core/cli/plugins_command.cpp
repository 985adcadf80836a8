#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/usage_error.hpp"
#include "io/install_layout.hpp"
#include "io/json.hpp"
#include "pipeline/descriptor_lookup.hpp"
#include "plugin/plugin_loader.hpp"
#include "shader/shader_search_path.hpp"

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

namespace aolab {

namespace {

const char* type_name(ParamType type) {
  switch (type) {
    case ParamType::Float: return "float";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::Enum: return "enum";
    case ParamType::FloatList: return "float list";
  }
  return "?";
}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string default_text(const ParamInfo& param) {
  switch (param.type) {
    case ParamType::Bool: return param.default_value != 0 ? "true" : "false";
    case ParamType::Enum: return param.choices[static_cast<int>(param.default_value)];
    case ParamType::FloatList: {
      std::string list = "[";
      for (std::uint32_t i = 0; i < param.default_list_count; ++i)
        list += (i ? ", " : "") + format_number(param.default_list[i]);
      return list + "]";
    }
    default: return format_number(param.default_value);
  }
}

std::string range_text(const ParamInfo& param) {
  if (param.type == ParamType::Bool) return "";
  if (param.type == ParamType::Enum) {
    std::string choices;
    for (std::uint32_t i = 0; i < param.choice_count; ++i) choices += (i ? " | " : "") + std::string(param.choices[i]);
    return choices;
  }
  return "[" + format_number(param.min) + ", " + format_number(param.max) + "]";
}

// "cost", or "quality, not tuned" for a choice tune never searches.
std::string role_text(const ParamInfo& param) {
  return std::string(role_name(param.role)) + (param.tunable ? "" : ", not tuned");
}

std::string optional_text(const SlotInfo& slot) {
  if (!slot.optional) return "";
  const ParamCondition& condition = slot.required_when;
  if (!condition.param) return ", optional";
  return ", needed when " + std::string(condition.param) + " = " + condition.choice;
}

std::string slots_text(const SlotInfo* slots, std::uint32_t count) {
  std::string text;
  for (std::uint32_t i = 0; i < count; ++i) {
    text += (i ? ", " : "") + std::string(slots[i].name) + " (" + format_name(slots[i].format);
    if (slots[i].scale != 1.0f) text += ", x" + format_number(slots[i].scale);
    text += optional_text(slots[i]) + ")";
  }
  return text.empty() ? "none" : text;
}

void print_text(const PluginRegistry& plugins) {
  for (const PluginRegistry::Entry& entry : plugins.entries()) {
    const PluginDescriptor& plugin = *entry.descriptor;
    std::cout << plugin.id << " " << plugin.version << (plugin.base_technique ? " (base technique)" : "") << ": "
              << plugin.summary << "\n  file:    " << entry.file.string()
              << "\n  inputs:  " << slots_text(plugin.inputs, plugin.input_count)
              << "\n  outputs: " << slots_text(plugin.outputs, plugin.output_count) << "\n";
    for (std::uint32_t i = 0; i < plugin.param_count; ++i) {
      const ParamInfo& param = plugin.params[i];
      char line[320];
      std::snprintf(line, sizeof line, "  %-16s %-6s %-19s default %-8s %-22s %-4s ", param.id, type_name(param.type),
                    role_text(param).c_str(), default_text(param).c_str(), range_text(param).c_str(), param.unit);
      std::cout << line << param.doc << "\n";
    }
  }
}

// A table cell: a '|' inside it would end the cell.
std::string cell(const std::string& text) {
  std::string escaped;
  for (char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
  return escaped;
}

void print_markdown(const PluginDescriptor& plugin) {
  std::cout << "| parameter | type | role | default | range | unit | effect |\n|---|---|---|---|---|---|---|\n";
  for (std::uint32_t i = 0; i < plugin.param_count; ++i) {
    const ParamInfo& param = plugin.params[i];
    std::cout << "| `" << param.id << "` | " << type_name(param.type) << " | " << role_text(param) << " | "
              << cell(default_text(param)) << " | "
              << cell(range_text(param)) << " | " << param.unit << " | " << cell(param.doc) << " |\n";
  }
  std::cout << "\nInputs: " << slots_text(plugin.inputs, plugin.input_count)
            << ". Outputs: " << slots_text(plugin.outputs, plugin.output_count) << ".\n";
}

Json slots_json(const SlotInfo* slots, std::uint32_t count) {
  Json json = Json::array();
  for (std::uint32_t i = 0; i < count; ++i) {
    json.push_back({{"name", slots[i].name},
                    {"format", format_name(slots[i].format)},
                    {"scale", slots[i].scale},
                    {"optional", slots[i].optional},
                    {"doc", slots[i].doc}});
    if (const ParamCondition& condition = slots[i].required_when; condition.param)
      json.back()["required_when"] = {{"param", condition.param}, {"choice", condition.choice}};
  }
  return json;
}

// The default, its range or choices, in the JSON type of the parameter's values.
void put_values(Json& json, const ParamInfo& param) {
  if (param.type == ParamType::Enum) {
    json["default"] = default_text(param);
    json["choices"] = Json(std::vector<std::string>(param.choices, param.choices + param.choice_count));
    return;
  }
  if (param.type == ParamType::Bool) {
    json["default"] = param.default_value != 0;
    return;
  }
  json["default"] = param.type == ParamType::FloatList
                        ? Json(std::vector<double>(param.default_list, param.default_list + param.default_list_count))
                        : Json(param.default_value);
  json["min"] = param.min;
  json["max"] = param.max;
}

Json param_json(const ParamInfo& param) {
  Json json = {{"id", param.id},
               {"label", param.label},
               {"type", type_name(param.type)},
               {"role", role_name(param.role)},
               {"tunable", param.tunable}};
  put_values(json, param);
  json["unit"] = param.unit;
  json["doc"] = param.doc;
  return json;
}

void print_json(const PluginRegistry& plugins) {
  Json json = Json::array();
  for (const PluginRegistry::Entry& entry : plugins.entries()) {
    const PluginDescriptor& plugin = *entry.descriptor;
    Json params = Json::array();
    for (std::uint32_t i = 0; i < plugin.param_count; ++i) params.push_back(param_json(plugin.params[i]));
    json.push_back({{"id", plugin.id},
                    {"version", plugin.version},
                    {"summary", plugin.summary},
                    {"file", entry.file.string()},
                    {"base_technique", plugin.base_technique},
                    {"inputs", slots_json(plugin.inputs, plugin.input_count)},
                    {"outputs", slots_json(plugin.outputs, plugin.output_count)},
                    {"params", params}});
  }
  std::cout << json_text(json);
}

// Everything this aolab reads its plugins and shaders from, resolved: what an install is checked by.
void print_paths(const PluginRegistry& plugins) {
  std::cout << "core library: " << install_layout().core_library.string() << "\n";
  for (const std::filesystem::path& folder : plugin_search_path()) std::cout << "plugin folder: " << folder.string() << "\n";
  const ShaderSearchPath shaders = ShaderSearchPath::standard();
  for (const std::filesystem::path& root : shaders.roots())
    std::cout << "shader root: " << root.string() << "\n";
  for (const PluginRegistry::Entry& entry : plugins.entries())
    std::cout << "plugin " << entry.descriptor->id << ": " << entry.file.string() << "\n";
}

struct PluginsArgs {
  bool json = false;
  bool paths = false;
  std::optional<std::string> markdown;  // a plugin's id
};

void declare_plugins_options(CLI::App& command, PluginsArgs& args) {
  command.add_flag("--json", args.json, "prints the list as JSON");
  add_parsed<std::optional<std::string>>(command, "--markdown", "ID", args.markdown,
                                         [](const std::string& id) { return id; },
                                         "prints one plugin's parameter table for the docs");
  command.add_flag("--paths", args.paths,
                   "prints where this aolab reads from: its libaolab_core, the plugin folders and shader roots in "
                   "search order, and each plugin's library");
}

int plugins_command(const PluginsArgs& args, const CLI::App& command) {
  require_at_most_one(command, {"--json", "--markdown", "--paths"});
  PluginRegistry plugins;
  LoadReport report;
  load_plugins(plugin_search_path(), plugins, report);
  for (const std::string& problem : report.problems) std::cerr << "aolab: warning: " << problem << "\n";

  if (args.json) {
    print_json(plugins);
  } else if (args.paths) {
    print_paths(plugins);
  } else if (args.markdown) {
    const PluginDescriptor* plugin = plugins.find(*args.markdown);
    if (!plugin) throw UsageError("unknown plugin '" + *args.markdown + "'");
    print_markdown(*plugin);
  } else {
    print_text(plugins);
  }
  return 0;
}

}  // namespace

Command declare_plugins(CLI::App& aolab) {
  return declare_command<PluginsArgs>(
      aolab, "plugins",
      "Lists every plugin found with its declared parameters, inputs and outputs. AOLAB_PLUGIN_PATH and "
      "AOLAB_SHADER_PATH take ':'-separated folders, searched first.",
      declare_plugins_options, plugins_command);
}

}  // namespace aolab
