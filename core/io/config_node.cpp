#include "io/config_node.hpp"

#include "io/config_error.hpp"
#include "io/did_you_mean.hpp"

#include <algorithm>
#include <span>

namespace aolab {

ConfigNode::ConfigNode(const YAML::Node& root, const SourceMap& sources)
    : ConfigNode(root, "", sources.locate(root, sources.whole_file()), sources) {}

ConfigNode::ConfigNode(const YAML::Node& node, std::string key, SourceLocation location, const SourceMap& sources)
    : node_(node), key_(std::move(key)), location_(std::move(location)), sources_(&sources) {}

ConfigNode ConfigNode::renamed(std::string key) const { return {node_, std::move(key), location_, *sources_}; }

ConfigNode ConfigNode::child(const YAML::Node& node, std::string key) const {
  return {node, std::move(key), sources_->locate(node, location_), *sources_};
}

std::string ConfigNode::child_key(std::string_view name) const {
  return key_.empty() ? std::string(name) : key_ + "." + std::string(name);
}

std::string ConfigNode::subject() const { return key_.empty() ? "the config" : key_; }

void ConfigNode::expect_map() const {
  if (!node_.IsMap()) fail(subject() + " must be a map, got " + describe());
}

std::vector<ConfigNode::Entry> ConfigNode::entries() const {
  expect_map();
  std::vector<Entry> result;
  for (const auto& pair : node_) {
    if (!pair.first.IsScalar())
      throw ConfigError(sources_->locate(pair.first, location_), subject() + " has a key that is not a name");
    const std::string& name = pair.first.Scalar();
    ConfigNode value = child(pair.second, child_key(name));
    // A key that an override wrote has no position of its own; the override locates it.
    SourceLocation name_location =
        value.location_.origin.empty() ? sources_->locate(pair.first, location_) : value.location_;
    const bool repeated = std::any_of(result.begin(), result.end(), [&](const Entry& e) { return e.name == name; });
    if (repeated) throw ConfigError(name_location, "duplicate key '" + value.key_ + "'");
    result.push_back({name, std::move(name_location), std::move(value)});
  }
  return result;
}

std::optional<ConfigNode> ConfigNode::find(std::string_view name) const {
  for (Entry& entry : entries())
    if (entry.name == name) return std::move(entry.value);
  return std::nullopt;
}

ConfigNode ConfigNode::at(std::string_view name) const {
  if (std::optional<ConfigNode> found = find(name)) return *std::move(found);
  fail("missing required key '" + child_key(name) + "'");
}

void ConfigNode::expect_keys(std::initializer_list<std::string_view> allowed) const {
  const std::span<const std::string_view> names(allowed.begin(), allowed.size());
  for (const Entry& entry : entries())
    if (std::find(names.begin(), names.end(), entry.name) == names.end())
      throw ConfigError(entry.name_location,
                        "unknown key '" + entry.value.key_ + "'" + did_you_mean(entry.name, names));
}

std::vector<ConfigNode> ConfigNode::elements() const {
  if (!node_.IsSequence()) fail(subject() + " must be a list, got " + describe());
  std::vector<ConfigNode> result;
  for (const YAML::Node& element : node_)
    result.push_back(child(element, key_ + "[" + std::to_string(result.size()) + "]"));
  return result;
}

std::string ConfigNode::describe() const {
  switch (node_.Type()) {
    case YAML::NodeType::Scalar: return "'" + node_.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list of " + std::to_string(node_.size());
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

void ConfigNode::fail(const std::string& message) const { throw ConfigError(location_, message); }

}  // namespace aolab
