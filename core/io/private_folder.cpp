#include "io/private_folder.hpp"

#include <cerrno>
#include <cstdlib>
#include <string>
#include <system_error>

namespace aolab {

namespace fs = std::filesystem;

namespace {

class PrivateFolder {
 public:
  PrivateFolder() {
    std::string name = (fs::temp_directory_path() / "aolab-XXXXXX").string();
    if (!::mkdtemp(name.data()))
      throw fs::filesystem_error("cannot create a private temp folder", name, std::error_code(errno, std::generic_category()));
    path_ = name;
  }
  ~PrivateFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;

  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

const fs::path& private_folder() {
  static const PrivateFolder folder;
  return folder.path();
}

}  // namespace aolab
