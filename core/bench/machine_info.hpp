// What a result row records about where it was measured.
#pragma once

#include <string>

namespace aolab {

struct MachineInfo {
  std::string host;
  std::string cpu;    // the first "model name" of /proc/cpuinfo
  int cores = 0;      // online logical cores
  std::string git;    // `git rev-parse --short HEAD` of the source tree, or "unknown"
};

MachineInfo machine_info();

}  // namespace aolab
