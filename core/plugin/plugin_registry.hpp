// Every plugin the host knows, by id. Filled by the loader (or directly, by tests).
#pragma once

#include <aolab/plugin.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {

// An opened plugin library: the registries that list its plugin and the passes made from it share
// it, and the last of them to let go closes it (dlclose). Null for plugins built into the host.
using PluginLibrary = std::shared_ptr<void>;

class PluginRegistry {
 public:
  struct Entry {
    const PluginDescriptor* descriptor;
    std::filesystem::path file;  // the shared library it came from; empty for built-in ones
    PluginLibrary library;       // holds `descriptor` in memory
  };

  // Returns false (and keeps the first) when a plugin with the same id is already registered.
  bool add(const PluginDescriptor& descriptor, std::filesystem::path file = {}, PluginLibrary library = {});
  // Puts `descriptor` of `library` in place of the registered plugin with its id, keeping the file;
  // returns false when no plugin has that id.
  bool replace(const PluginDescriptor& descriptor, PluginLibrary library = {});
  const PluginDescriptor* find(std::string_view id) const;
  const Entry* entry(std::string_view id) const;
  const Entry* entry_from(const std::filesystem::path& file) const;  // the plugin loaded from `file`
  // The library `descriptor` lives in, for a pass made from it to keep open; null when unlisted.
  PluginLibrary library_of(const PluginDescriptor& descriptor) const;
  const std::vector<Entry>& entries() const { return entries_; }  // sorted by id

 private:
  std::vector<Entry> entries_;
};

}  // namespace aolab
