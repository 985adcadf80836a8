// Command-line `--set KEY=VALUE` overrides, applied to a config tree before it is validated.
//
// KEY is a dotted path: output.<field>, scene, camera.<field>, or <pass>.<field> with the pass
// found by name, where <pass>.<param> and <pass>.base.<param> are short for <pass>.params.<param>
// and <pass>.base.params.<param>. VALUE is YAML, so "2", "[0, 2, 5]" and "bilateral" all work.
// What an override writes is validated like the rest of the file, and errors about it name the
// override ("--set ao.radius=500") instead of a file position.
#pragma once

#include "io/source_map.hpp"

#include <yaml-cpp/yaml.h>

#include <span>
#include <string>

namespace aolab {

// Applies `overrides` in order (a later one wins) to `config`, a map, and records in `sources`
// which nodes each wrote.
void apply_overrides(YAML::Node& config, std::span<const std::string> overrides, SourceMap& sources);

// "--set KEY=VALUE": the origin of errors about the override `text`, so a caller that took the
// override from elsewhere (a sweep line, --size) can point the error there instead.
std::string override_origin(const std::string& text);

}  // namespace aolab
