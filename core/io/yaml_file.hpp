// Reading a YAML file for validation: a missing file or a syntax error is a ConfigError located in
// the file.
#pragma once

#include "io/source_map.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace aolab {

YAML::Node read_yaml_file(const std::filesystem::path& file, const SourceMap& sources);

}  // namespace aolab
