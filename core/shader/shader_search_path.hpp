// Ordered root folders that shader paths such as "common/fullscreen.vert" are relative to.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace aolab {

class ShaderSearchPath {
 public:
  ShaderSearchPath() = default;
  explicit ShaderSearchPath(std::vector<std::filesystem::path> roots) : roots_(std::move(roots)) {}

  // AOLAB_SHADER_PATH (colon-separated) first, then the shared shaders (the source tree's
  // shaders/ and plugins/ for a build-tree aolab, so an edited shader needs no rebuild;
  // <prefix>/share/aolab/shaders for an installed one), then `shaders/` in each plugin folder
  // (plugin_search_path), where a plugin's own shaders are installed as shaders/<plugin>/.
  static ShaderSearchPath standard();

  // The first existing root/relative, absolute and normalised.
  std::optional<std::filesystem::path> find(std::string_view relative) const;
  // As find(); throws std::runtime_error naming every root when no root has the file.
  std::filesystem::path resolve(std::string_view relative) const;

  const std::vector<std::filesystem::path>& roots() const { return roots_; }

 private:
  std::vector<std::filesystem::path> roots_;
};

}  // namespace aolab
