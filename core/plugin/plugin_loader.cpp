#include "plugin/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace aolab {

namespace fs = std::filesystem;

std::vector<fs::path> plugin_search_path() {
  std::vector<fs::path> folders;
  if (const char* env = std::getenv("AOLAB_PLUGIN_PATH")) {
    std::stringstream list(env);
    for (std::string folder; std::getline(list, folder, ':');)
      if (!folder.empty()) folders.push_back(fs::absolute(folder));
  }
  folders.push_back(AOLAB_BUILD_PLUGIN_DIR);
  folders.push_back(AOLAB_INSTALL_PLUGIN_DIR);
  return folders;
}

void load_plugin(const fs::path& file, PluginRegistry& registry, LoadReport& report) {
  const std::string name = file.string();
  void* library = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    report.problems.push_back(name + ": cannot load plugin: " + dlerror());
    return;
  }
  auto entry = reinterpret_cast<PluginEntryFn>(dlsym(library, kPluginEntrySymbol));
  if (!entry) {
    report.problems.push_back(name + ": not an aolab plugin (no " + kPluginEntrySymbol + " symbol)");
    dlclose(library);
    return;
  }
  const PluginDescriptor* descriptor = entry();
  if (!descriptor || descriptor->abi_version != kAbiVersion) {
    const std::string found = descriptor ? std::to_string(descriptor->abi_version) : "none";
    report.problems.push_back(name + ": plugin ABI version " + found + ", host ABI version " +
                              std::to_string(kAbiVersion) + "; plugin skipped (rebuild it against this SDK)");
    dlclose(library);
    return;
  }
  if (!registry.add(*descriptor, file)) {
    report.problems.push_back(name + ": plugin '" + descriptor->id + "' already loaded from " +
                              registry.entry(descriptor->id)->file.string() + "; this copy skipped");
    dlclose(library);
  }
  // A registered plugin's library stays loaded for the life of the process.
}

void load_plugins(const std::vector<fs::path>& folders, PluginRegistry& registry, LoadReport& report) {
  for (const fs::path& folder : folders) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) continue;
    std::vector<fs::path> files;
    for (const fs::directory_entry& item : fs::directory_iterator(folder, error)) {
      const std::string file_name = item.path().filename().string();
      if (item.path().extension() == ".so" && file_name.starts_with("aolab_")) files.push_back(item.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) load_plugin(file, registry, report);
  }
}

}  // namespace aolab
