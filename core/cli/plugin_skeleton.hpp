// The files `aolab new-plugin` writes: a technique that builds against the installed SDK and passes
// `aolab check` unchanged, for its author to edit.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace aolab {

enum class SkeletonKind { Fullscreen, Multipass };

struct SkeletonFile {
  std::string name;  // relative to the plugin's folder
  std::string text;
};

// `id` names the plugin, its library (aolab_<id>.so) and its shader folder.
std::vector<SkeletonFile> plugin_skeleton(std::string_view id, SkeletonKind kind);

}  // namespace aolab
