#include "shader/shader_search_path.hpp"

#include "io/install_layout.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace aolab {
namespace {

std::vector<std::filesystem::path> split_path_list(std::string_view list) {
  std::vector<std::filesystem::path> paths;
  while (!list.empty()) {
    const std::size_t colon = list.find(':');
    const std::string_view entry = list.substr(0, colon);
    if (!entry.empty()) paths.emplace_back(entry);
    list = colon == std::string_view::npos ? std::string_view() : list.substr(colon + 1);
  }
  return paths;
}

void add_if_folder(std::vector<std::filesystem::path>& roots, const std::filesystem::path& folder) {
  if (std::filesystem::is_directory(folder)) roots.push_back(folder);
}

}  // namespace

ShaderSearchPath ShaderSearchPath::standard() {
  const char* from_environment = std::getenv("AOLAB_SHADER_PATH");
  std::vector<std::filesystem::path> roots = split_path_list(from_environment ? from_environment : "");
  for (const std::filesystem::path& root : install_layout().shader_roots) add_if_folder(roots, root);
  for (const std::filesystem::path& folder : plugin_search_path()) add_if_folder(roots, folder / "shaders");
  return ShaderSearchPath(std::move(roots));
}

std::optional<std::filesystem::path> ShaderSearchPath::find(std::string_view relative) const {
  for (const std::filesystem::path& root : roots_) {
    const std::filesystem::path candidate = root / relative;
    if (std::filesystem::is_regular_file(candidate)) return std::filesystem::absolute(candidate).lexically_normal();
  }
  return std::nullopt;
}

std::filesystem::path ShaderSearchPath::resolve(std::string_view relative) const {
  if (std::optional<std::filesystem::path> file = find(relative)) return *file;
  std::string roots;
  for (const std::filesystem::path& root : roots_) roots += (roots.empty() ? "" : ", ") + root.string();
  throw std::runtime_error("shader '" + std::string(relative) + "' not found in: " + roots);
}

}  // namespace aolab
