// Where a config value came from: a position in a file, or a --set override on the command line.
#pragma once

#include <string>

namespace aolab {

struct SourceLocation {
  std::string file;
  int line = 0;        // 1-based; 0 when the location is the whole file
  int column = 0;      // 1-based
  std::string origin;  // "--set ao.radius=2" for command-line values; empty for file positions

  // "configs/a.yaml:12:7", "--set ao.radius=2", or "configs/a.yaml".
  std::string str() const {
    if (!origin.empty()) return origin;
    if (line == 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

}  // namespace aolab
