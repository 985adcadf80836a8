#include "plugin/plugin_loader.hpp"

#include "io/private_folder.hpp"
#include "plugin/declaration_check.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <stdexcept>

namespace aolab {

namespace fs = std::filesystem;

namespace {

struct OpenedPlugin {
  PluginLibrary library;
  const PluginDescriptor* descriptor = nullptr;  // null: a problem was reported, nothing is open
};

// Opens the library at `path` and checks its entry point, ABI version and declaration. Problems
// name `file`, of which `path` may be a copy.
OpenedPlugin open_plugin(const fs::path& path, const fs::path& file, LoadReport& report) {
  const std::string name = file.string();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    report.problems.push_back(name + ": cannot load plugin: " + dlerror());
    return {};
  }
  PluginLibrary library(handle, dlclose);  // closed on every early return
  auto entry = reinterpret_cast<PluginEntryFn>(dlsym(handle, kPluginEntrySymbol));
  if (!entry) {
    report.problems.push_back(name + ": not an aolab plugin (no " + kPluginEntrySymbol + " symbol)");
    return {};
  }
  const PluginDescriptor* descriptor = entry();
  if (!descriptor || descriptor->abi_version != kAbiVersion) {
    const std::string found = descriptor ? std::to_string(descriptor->abi_version) : "none";
    report.problems.push_back(name + ": plugin ABI version " + found + ", host ABI version " +
                              std::to_string(kAbiVersion) + "; plugin skipped (rebuild it against this SDK)");
    return {};
  }
  if (const std::optional<std::string> problem = declaration_problem(*descriptor)) {
    report.problems.push_back(name + ": plugin '" + descriptor->id + "': " + *problem + "; plugin skipped");
    return {};
  }
  return {std::move(library), descriptor};
}

// glibc's dlopen hands back the library already loaded from the same path (or file), so a rebuilt
// one is opened from a copy under a name of its own, in the process's private folder: in the shared
// temp folder another user could plant a link there, or swap the file before it is opened.
fs::path fresh_copy(const fs::path& file) {
  static int counter = 0;
  const fs::path copy = private_folder() / (std::to_string(counter++) + "_" + file.filename().string());
  fs::copy_file(file, copy);
  return copy;
}

}  // namespace

void load_plugin(const fs::path& file, PluginRegistry& registry, LoadReport& report) {
  const OpenedPlugin plugin = open_plugin(file, file, report);
  if (!plugin.descriptor) return;
  if (!registry.add(*plugin.descriptor, file, plugin.library))
    report.problems.push_back(file.string() + ": plugin '" + plugin.descriptor->id + "' already loaded from " +
                              registry.entry(plugin.descriptor->id)->file.string() + "; this copy skipped");
}

bool reload_plugin(const fs::path& file, PluginRegistry& registry, LoadReport& report) {
  const PluginRegistry::Entry* loaded = registry.entry_from(file);
  if (!loaded) throw std::logic_error(file.string() + ": no registered plugin was loaded from it");
  fs::path copy;
  try {
    copy = fresh_copy(file);
  } catch (const fs::filesystem_error& error) {
    report.problems.push_back(file.string() + ": cannot load plugin: " + error.code().message());
    return false;
  }
  const OpenedPlugin plugin = open_plugin(copy, file, report);
  std::error_code ignored;
  fs::remove(copy, ignored);  // the loaded library stays mapped
  if (!plugin.descriptor) return false;
  if (std::string_view(plugin.descriptor->id) != loaded->descriptor->id) {
    report.problems.push_back(file.string() + ": now declares plugin '" + plugin.descriptor->id + "', not '" +
                              loaded->descriptor->id + "'; reload skipped");
    return false;
  }
  registry.replace(*plugin.descriptor, plugin.library);  // the previous library closes with its last pass
  return true;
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
