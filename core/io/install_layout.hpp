// Where this copy of aolab finds its plugins, shaders and data files.
//
// A build-tree copy (its libaolab_core is the one the build made) reads the build's plugins and the
// source tree's shaders and data, so an edited shader needs no install. Any other copy is an install:
// it finds everything relative to the folder its libaolab_core was loaded from (<prefix>/lib),
// wherever the prefix was copied, and never reads the build or source tree.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace aolab {

struct InstallLayout {
  std::filesystem::path core_library;             // the libaolab_core this process loaded
  std::filesystem::path plugin_folder;            // the built-in plugins
  std::vector<std::filesystem::path> shader_roots;  // shared shaders (common/); the tree's plugins/ in a build
  std::filesystem::path data_folder;              // configs/ and scripts/
  std::optional<std::filesystem::path> source_tree;  // a build-tree copy's sources
};

const InstallLayout& install_layout();

// Where plugins are looked for, in order: AOLAB_PLUGIN_PATH (colon-separated), then the built-in
// plugins' folder: the build's for a build-tree aolab, <prefix>/lib/aolab/plugins for an installed
// one (see install_layout). Never the working directory.
std::vector<std::filesystem::path> plugin_search_path();

}  // namespace aolab
