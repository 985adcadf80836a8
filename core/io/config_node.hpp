// A node of the config tree as validation sees it: the YAML value, where it came from, and the
// dotted key that names it in messages ("camera.eye", "ao.radius", "passes[2]").
#pragma once

#include "io/source_location.hpp"
#include "io/source_map.hpp"

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {

class ConfigNode {
 public:
  struct Entry;

  // The whole document.
  ConfigNode(const YAML::Node& root, const SourceMap& sources);

  const YAML::Node& yaml() const { return node_; }
  const std::string& key() const { return key_; }
  const SourceLocation& location() const { return location_; }

  // The same node under another name in messages: a pass by its name rather than "passes[2]".
  ConfigNode renamed(std::string key) const;

  // Map access; each fails unless this is a map that has no key twice.
  void expect_map() const;
  std::vector<Entry> entries() const;
  std::optional<ConfigNode> find(std::string_view name) const;
  ConfigNode at(std::string_view name) const;  // fails when the key is absent
  void expect_keys(std::initializer_list<std::string_view> allowed) const;

  std::vector<ConfigNode> elements() const;  // fails unless this is a sequence

  std::string describe() const;  // the value as "got ..." in a message shows it
  [[noreturn]] void fail(const std::string& message) const;

 private:
  ConfigNode(const YAML::Node& node, std::string key, SourceLocation location, const SourceMap& sources);
  ConfigNode child(const YAML::Node& node, std::string key) const;
  std::string child_key(std::string_view name) const;
  std::string subject() const;

  YAML::Node node_;
  std::string key_;
  SourceLocation location_;
  const SourceMap* sources_;
};

// One `name: value` of a map.
struct ConfigNode::Entry {
  std::string name;
  SourceLocation name_location;
  ConfigNode value;
};

}  // namespace aolab
