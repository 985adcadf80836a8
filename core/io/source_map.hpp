// Where each node of a config tree came from: its position in the file, or the --set override
// that wrote it.
#pragma once

#include "io/source_location.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace aolab {

class SourceMap {
 public:
  explicit SourceMap(const std::filesystem::path& file) : file_(file.string()) {}

  SourceLocation whole_file() const { return {file_, 0, 0, {}}; }
  SourceLocation position(const YAML::Mark& mark) const {
    return mark.is_null() ? whole_file() : SourceLocation{file_, mark.line + 1, mark.column + 1, {}};
  }

  // `value` now sits in the tree in place of what the file said.
  void add_override(const YAML::Node& value, const SourceLocation& origin) { overrides_.emplace_back(value, origin); }

  // `enclosing` is the location of the node's parent. Nodes inside an override, and nodes made
  // while applying one, have no file position of their own and take their parent's.
  SourceLocation locate(const YAML::Node& node, const SourceLocation& enclosing) const;

 private:
  std::string file_;
  std::vector<std::pair<YAML::Node, SourceLocation>> overrides_;
};

}  // namespace aolab
