#include "plugin/plugin_registry.hpp"

#include <algorithm>

namespace aolab {

bool PluginRegistry::add(const PluginDescriptor& descriptor, std::filesystem::path file, PluginLibrary library) {
  if (find(descriptor.id)) return false;
  auto position = std::lower_bound(entries_.begin(), entries_.end(), std::string_view(descriptor.id),
                                   [](const Entry& e, std::string_view id) { return e.descriptor->id < id; });
  entries_.insert(position, Entry{&descriptor, std::move(file), std::move(library)});
  return true;
}

bool PluginRegistry::replace(const PluginDescriptor& descriptor, PluginLibrary library) {
  for (Entry& e : entries_)
    if (e.descriptor->id == std::string_view(descriptor.id)) {
      e.descriptor = &descriptor;
      e.library = std::move(library);
      return true;
    }
  return false;
}

const PluginRegistry::Entry* PluginRegistry::entry_from(const std::filesystem::path& file) const {
  for (const Entry& e : entries_)
    if (!file.empty() && e.file == file) return &e;
  return nullptr;
}

PluginLibrary PluginRegistry::library_of(const PluginDescriptor& descriptor) const {
  for (const Entry& e : entries_)
    if (e.descriptor == &descriptor) return e.library;
  return nullptr;
}

const PluginRegistry::Entry* PluginRegistry::entry(std::string_view id) const {
  for (const Entry& e : entries_)
    if (e.descriptor->id == id) return &e;
  return nullptr;
}

const PluginDescriptor* PluginRegistry::find(std::string_view id) const {
  const Entry* e = entry(id);
  return e ? e->descriptor : nullptr;
}

}  // namespace aolab
