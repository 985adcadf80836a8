// Finds plugin shared libraries and registers the ones whose ABI version matches the host's; reloads
// a rebuilt one.
#pragma once

#include "plugin/plugin_registry.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace aolab {

struct LoadReport {
  std::vector<std::string> problems;  // one line each: file and what was wrong; the plugin is skipped
};

// Loads one library; on a problem, appends to report and registers nothing.
void load_plugin(const std::filesystem::path& file, PluginRegistry& registry, LoadReport& report);
// Loads a fresh copy of `file` (made in the process's private folder and removed once opened), a
// library a plugin of `registry` came from (rebuilt since), and puts its plugin in place of the old
// one, whose library closes once no registry or pass holds it. On a problem (an ABI mismatch, a
// different plugin id), appends to report, leaves the registry as it was and returns false.
bool reload_plugin(const std::filesystem::path& file, PluginRegistry& registry, LoadReport& report);
// Loads every aolab_*.so in the folders, in order; a later duplicate id is reported and skipped.
void load_plugins(const std::vector<std::filesystem::path>& folders, PluginRegistry& registry, LoadReport& report);

}  // namespace aolab
