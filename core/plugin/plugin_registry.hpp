// Every plugin the host knows, by id. Filled by the loader (or directly, by tests).
#pragma once

#include <aolab/plugin.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {

class PluginRegistry {
 public:
  struct Entry {
    const PluginDescriptor* descriptor;
    std::filesystem::path file;  // the shared library it came from; empty for built-in ones
  };

  // Returns false (and keeps the first) when a plugin with the same id is already registered.
  bool add(const PluginDescriptor& descriptor, std::filesystem::path file = {});
  // Puts `descriptor` in place of the registered plugin with its id, keeping the file; returns false
  // when no plugin has that id.
  bool replace(const PluginDescriptor& descriptor);
  const PluginDescriptor* find(std::string_view id) const;
  const Entry* entry(std::string_view id) const;
  const Entry* entry_from(const std::filesystem::path& file) const;  // the plugin loaded from `file`
  const std::vector<Entry>& entries() const { return entries_; }  // sorted by id

 private:
  std::vector<Entry> entries_;
};

}  // namespace aolab
