#include "shader/source_excerpt.hpp"

#include <fstream>
#include <optional>
#include <regex>
#include <vector>

namespace aolab {
namespace {

struct Located {
  std::string file;
  int line = 0;
  bool operator==(const Located&) const = default;
};

std::optional<Located> location_of(const std::string& message_line) {
  static const std::regex located(R"(^([^:]+):(\d{1,9}):)");
  std::smatch match;
  if (!std::regex_search(message_line, match, located)) return std::nullopt;
  return Located{match[1], std::stoi(match[2])};
}

std::optional<std::string> source_line(const Located& location) {
  std::ifstream in(location.file);
  std::string line;
  for (int i = 1; std::getline(in, line); ++i)
    if (i == location.line) return line;
  return std::nullopt;
}

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> lines;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    lines.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

}  // namespace

// A driver often gives several lines for one place (an error and its candidates): the source line
// follows the last of them.
std::string with_source_lines(std::string_view message) {
  const std::vector<std::string> lines = lines_of(message);
  std::string result;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) result += '\n';
    result += lines[i];
    const std::optional<Located> here = location_of(lines[i]);
    if (!here || (i + 1 < lines.size() && location_of(lines[i + 1]) == here)) continue;
    if (const std::optional<std::string> source = source_line(*here)) result += "\n    " + *source;
  }
  return result;
}

}  // namespace aolab
