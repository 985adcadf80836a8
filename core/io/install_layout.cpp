#include "io/install_layout.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

namespace aolab {
namespace {

namespace fs = std::filesystem;

fs::path loaded_core_library() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&install_layout), &info) == 0 || !info.dli_fname)
    throw std::runtime_error("cannot tell where libaolab_core was loaded from");
  return fs::weakly_canonical(info.dli_fname);
}

bool same_folder(const fs::path& a, const fs::path& b) {
  return fs::weakly_canonical(a) == fs::weakly_canonical(b);
}

InstallLayout find_layout() {
  const fs::path library = loaded_core_library();
  if (same_folder(library.parent_path(), AOLAB_BUILD_CORE_DIR)) {
    const fs::path source = AOLAB_SOURCE_DIR;
    return {library, AOLAB_BUILD_PLUGIN_DIR, {source / "shaders", source / "plugins"}, source, source};
  }
  const fs::path data = (library.parent_path() / AOLAB_LIB_TO_DATA).lexically_normal();
  return {library, (library.parent_path() / AOLAB_LIB_TO_PLUGINS).lexically_normal(), {data / "shaders"}, data,
          std::nullopt};
}

}  // namespace

const InstallLayout& install_layout() {
  static const InstallLayout layout = find_layout();
  return layout;
}

std::vector<fs::path> plugin_search_path() {
  std::vector<fs::path> folders;
  if (const char* env = std::getenv("AOLAB_PLUGIN_PATH")) {
    std::stringstream list(env);
    for (std::string folder; std::getline(list, folder, ':');)
      if (!folder.empty()) folders.push_back(fs::absolute(folder));
  }
  folders.push_back(install_layout().plugin_folder);
  return folders;
}

}  // namespace aolab
