#include "bench/machine_info.hpp"

#include "io/install_layout.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <thread>

namespace aolab {
namespace {

std::string host_name() {
  std::array<char, 256> name{};
  return gethostname(name.data(), name.size() - 1) == 0 ? std::string(name.data()) : "unknown";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.starts_with("model name")) {
      const std::size_t value = line.find_first_not_of(" \t", line.find(':') + 1);
      return value == std::string::npos ? "unknown" : line.substr(value);
    }
  return "unknown";
}

// Read at run time, not built in, so a rebuilt-elsewhere binary still names the tree it ran from;
// an installed one has no tree to ask.
std::string git_revision() {
  const std::optional<std::filesystem::path>& source = install_layout().source_tree;
  if (!source) return "unknown";
  const std::string command = "git -C '" + source->string() + "' rev-parse --short HEAD 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "unknown";
  std::array<char, 64> buffer{};
  const std::size_t n = std::fread(buffer.data(), 1, buffer.size() - 1, pipe);
  const int status = pclose(pipe);
  std::string revision(buffer.data(), n);
  while (!revision.empty() && (revision.back() == '\n' || revision.back() == '\r')) revision.pop_back();
  return status == 0 && !revision.empty() ? revision : "unknown";
}

}  // namespace

MachineInfo machine_info() {
  return {host_name(), cpu_model(), static_cast<int>(std::thread::hardware_concurrency()), git_revision()};
}

}  // namespace aolab
