#include "pipeline/pass_reader.hpp"

#include "io/config_values.hpp"
#include "io/did_you_mean.hpp"
#include "pipeline/descriptor_lookup.hpp"
#include "pipeline/param_reader.hpp"
#include "pipeline/pass_scale.hpp"

#include <algorithm>
#include <cctype>

namespace aolab {
namespace {

bool is_identifier(std::string_view name) {
  const auto is_word_char = [](unsigned char c) { return std::isalnum(c) || c == '_'; };
  return !name.empty() && !std::isdigit(static_cast<unsigned char>(name.front())) &&
         std::all_of(name.begin(), name.end(), is_word_char);
}

std::string read_pass_name(const ConfigNode& node) {
  const std::string name = read_name(node);
  if (!is_identifier(name))
    node.fail(node.key() + " = '" + name +
              "' is not a valid pass name: use letters, digits and '_', not starting with a digit");
  return name;
}

const PluginDescriptor& read_plugin(const ConfigNode& node, const PluginRegistry& plugins) {
  const std::string id = read_name(node);
  if (const PluginDescriptor* plugin = plugins.find(id)) return *plugin;
  std::vector<std::string_view> known;
  for (const PluginRegistry::Entry& entry : plugins.entries()) known.emplace_back(entry.descriptor->id);
  node.fail("unknown plugin '" + id + "' in " + node.key() + did_you_mean(id, known));
}

BaseConfig read_base(const ConfigNode& node, const PluginRegistry& plugins) {
  node.expect_keys({"plugin", "params"});
  const ConfigNode plugin_node = node.at("plugin");
  const PluginDescriptor& plugin = read_plugin(plugin_node, plugins);
  if (!plugin.base_technique)
    plugin_node.fail("plugin '" + std::string(plugin.id) + "' in " + plugin_node.key() +
                     " is not a base technique, so it cannot run inside another pass");
  return {plugin.id, read_params(node.find("params"), plugin, node.key()), node.location()};
}

// `slot: pass.output`
InputBinding read_binding(const ConfigNode::Entry& entry) {
  const ConfigNode& value = entry.value;
  const std::string source = value.yaml().IsScalar() ? value.yaml().Scalar() : "";
  const std::size_t dot = source.find('.');
  const bool well_formed =
      dot != std::string::npos && dot > 0 && dot + 1 < source.size() && source.find('.', dot + 1) == std::string::npos;
  if (!well_formed) value.fail(value.key() + " must name an output as 'pass.output', got " + value.describe());
  return {entry.name, source.substr(0, dot), source.substr(dot + 1), value.location()};
}

std::vector<InputBinding> read_inputs(const std::optional<ConfigNode>& inputs, const PluginDescriptor& plugin) {
  std::vector<InputBinding> bindings;
  if (!inputs) return bindings;
  for (const ConfigNode::Entry& entry : inputs->entries()) {
    if (!find_slot(inputs_of(plugin), entry.name))
      throw ConfigError(entry.name_location, "unknown input '" + entry.value.key() + "' of plugin '" + plugin.id + "'" +
                                                 did_you_mean(entry.name, slot_names(inputs_of(plugin))));
    bindings.push_back(read_binding(entry));
  }
  return bindings;
}

void check_base(const ConfigNode& node, const PassConfig& pass) {
  if (pass.descriptor->wraps_base && !pass.base)
    node.fail("plugin '" + pass.plugin + "' of pass '" + pass.name +
              "' runs a base technique: add base: {plugin: ..., params: {...}}");
  if (!pass.descriptor->wraps_base && pass.base)
    node.at("base").fail("plugin '" + pass.plugin + "' of pass '" + pass.name + "' runs no base technique; remove " +
                         pass.name + ".base");
}

}  // namespace

PassConfig read_pass(const ConfigNode& element, const PluginRegistry& plugins) {
  const std::string name = read_pass_name(element.at("name"));
  const ConfigNode node = element.renamed(name);
  node.expect_keys({"name", "plugin", "params", "inputs", "base", "foveation", "scale"});
  const PluginDescriptor& plugin = read_plugin(node.at("plugin"), plugins);
  const std::optional<ConfigNode> base = node.find("base");
  const std::optional<ConfigNode> foveation = node.find("foveation");
  PassConfig pass{
      .name = name,
      .plugin = plugin.id,
      .descriptor = &plugin,
      .params = read_params(node.find("params"), plugin, name),
      .inputs = read_inputs(node.find("inputs"), plugin),
      .base = base ? std::optional(read_base(*base, plugins)) : std::nullopt,
      .foveation = foveation ? std::optional(read_foveation(*foveation, plugin)) : std::nullopt,
      .scale = read_scale(node.find("scale")),
      .location = node.location(),
  };
  check_base(node, pass);
  return pass;
}

}  // namespace aolab
