#include "pipeline/config_overrides.hpp"

#include "io/config_error.hpp"
#include "io/did_you_mean.hpp"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <array>
#include <string_view>
#include <utility>
#include <vector>

namespace aolab {
namespace {

constexpr std::array<std::string_view, 3> kTopLevelKeys{"output", "scene", "camera"};
constexpr std::array<std::string_view, 6> kPassFields{"plugin", "params", "inputs", "base", "foveation", "scale"};
constexpr std::array<std::string_view, 2> kBaseFields{"plugin", "params"};

bool contains(std::span<const std::string_view> names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

struct Override {
  std::string key;
  std::vector<std::string> path;  // `key` split at the dots
  YAML::Node value;
  SourceLocation origin;
};

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> path;
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    path.push_back(key.substr(start, dot - start));
    start = dot + 1;
  }
  path.push_back(key.substr(start));
  return path;
}

Override parse_override(const std::string& text) {
  Override result;
  result.origin.origin = override_origin(text);
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos)
    throw ConfigError(result.origin, "override '" + text + "' must have the form KEY=VALUE");
  result.key = text.substr(0, equals);
  result.path = split_key(result.key);
  if (std::any_of(result.path.begin(), result.path.end(), [](const std::string& name) { return name.empty(); }))
    throw ConfigError(result.origin, "override key '" + result.key + "' must be names separated by single dots");
  try {
    result.value = YAML::Load(text.substr(equals + 1));
  } catch (const YAML::DeepRecursion&) {
    throw ConfigError(result.origin, "override value for '" + result.key + "' is nested too deeply");
  } catch (const YAML::ParserException& error) {
    throw ConfigError(result.origin, "override value for '" + result.key + "' is not valid YAML: " + error.msg);
  }
  return result;
}

// The entries of `passes` that have a name; validation reports the others.
std::vector<std::pair<std::string, YAML::Node>> named_passes(const YAML::Node& config) {
  std::vector<std::pair<std::string, YAML::Node>> passes;
  const YAML::Node list = config["passes"];
  if (!list.IsSequence()) return passes;
  for (const YAML::Node& pass : list)
    if (pass.IsMap() && pass["name"].IsScalar()) passes.emplace_back(pass["name"].Scalar(), pass);
  return passes;
}

YAML::Node find_pass(const YAML::Node& config, const Override& change) {
  const std::string& name = change.path.front();
  std::vector<std::pair<std::string, YAML::Node>> passes = named_passes(config);
  std::vector<std::string_view> known(kTopLevelKeys.begin(), kTopLevelKeys.end());
  for (const auto& [pass_name, pass] : passes) {
    if (pass_name == name) return pass;
    known.push_back(pass_name);
  }
  throw ConfigError(change.origin,
                    "unknown pass '" + name + "' in override key '" + change.key + "'" + did_you_mean(name, known));
}

// Where under its pass a `<pass>.<field...>` override goes, with the shorthands spelt out.
std::vector<std::string> pass_field_path(const Override& change) {
  std::vector<std::string> path(change.path.begin() + 1, change.path.end());
  if (path.empty())
    throw ConfigError(change.origin, "override key '" + change.key +
                                         "' names a pass; set one of its fields, such as '" + change.key +
                                         ".plugin' or '" + change.key + ".<param>'");
  if (!contains(kPassFields, path[0]))
    path.insert(path.begin(), "params");
  else if (path[0] == "base" && path.size() > 1 && !contains(kBaseFields, path[1]))
    path.insert(path.begin() + 1, "params");
  return path;
}

// Sets `map` at `path` to the override's value, making maps for keys not there yet; those belong
// to the override, so errors about them (a misspelt key) point at it. A YAML::Node is a handle,
// so writing through this copy writes the tree; it recurses rather than loops because assigning
// one Node variable to another overwrites the node it points at.
void set_path(YAML::Node map, std::span<const std::string> path, const Override& change, SourceMap& sources) {
  if (path.size() == 1) {
    map[path.front()] = change.value;
    return;
  }
  YAML::Node child = map[path.front()];
  if (child.IsDefined() && !child.IsMap() && !child.IsNull())
    throw ConfigError(change.origin, "cannot set '" + change.key + "': '" + path.front() + "' is not a map");
  if (child.IsMap()) {
    set_path(child, path.subspan(1), change, sources);
    return;
  }
  YAML::Node created(YAML::NodeType::Map);
  map[path.front()] = created;
  sources.add_override(created, change.origin);
  set_path(created, path.subspan(1), change, sources);
}

void apply_override(YAML::Node& config, const Override& change, SourceMap& sources) {
  if (contains(kTopLevelKeys, change.path.front()))
    set_path(config, change.path, change, sources);
  else
    set_path(find_pass(config, change), pass_field_path(change), change, sources);
}

}  // namespace

void apply_overrides(YAML::Node& config, std::span<const std::string> overrides, SourceMap& sources) {
  for (const std::string& text : overrides) {
    const Override change = parse_override(text);
    apply_override(config, change, sources);
    sources.add_override(change.value, change.origin);
  }
}

std::string override_origin(const std::string& text) { return "--set " + text; }

}  // namespace aolab
