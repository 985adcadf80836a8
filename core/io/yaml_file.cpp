#include "io/yaml_file.hpp"

#include "io/config_error.hpp"

#include <yaml-cpp/depthguard.h>

#include <fstream>
#include <iterator>
#include <string>

namespace aolab {

YAML::Node read_yaml_file(const std::filesystem::path& file, const SourceMap& sources) {
  std::error_code error;
  std::ifstream stream(file, std::ios::binary);
  if (!std::filesystem::is_regular_file(file, error) || !stream)
    throw ConfigError(sources.whole_file(), "cannot read file");
  const std::string text{std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& too_deep) {
    throw ConfigError(sources.position(too_deep.mark), "YAML nested too deeply (" + std::to_string(too_deep.depth()) + " levels)");
  } catch (const YAML::ParserException& parse_error) {
    throw ConfigError(sources.position(parse_error.mark), "YAML syntax error: " + parse_error.msg);
  }
}

}  // namespace aolab
