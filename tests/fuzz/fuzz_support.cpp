#include "fuzz_support.hpp"

#include "plugin/plugin_loader.hpp"

#include <unistd.h>

#include <fstream>
#include <string>

namespace aolab::fuzz {

const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path folder = [] {
    std::filesystem::path scratch = std::filesystem::temp_directory_path() / ("aolab_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(scratch);
    return scratch;
  }();
  return folder;
}

std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, std::string_view extension) {
  const std::filesystem::path file = scratch_folder() / ("input" + std::string(extension));
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  return file;
}

const PluginRegistry& plugins() {
  static const PluginRegistry registry = [] {
    PluginRegistry loaded;
    LoadReport report;
    load_plugins({AOLAB_BUILD_PLUGIN_DIR}, loaded, report);
    return loaded;
  }();
  return registry;
}

}  // namespace aolab::fuzz
