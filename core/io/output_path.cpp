#include "io/output_path.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace aolab {

namespace fs = std::filesystem;

std::optional<std::string> folder_problem(const fs::path& folder) {
  if (folder.empty()) return "the path is empty";
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) return error.message();
  if (!fs::is_directory(folder, error)) return "not a directory";
  const fs::path probe = folder / (".aolab-write-test-" + std::to_string(getpid()));
  const int descriptor = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (descriptor < 0) return std::strerror(errno);
  ::close(descriptor);
  fs::remove(probe, error);
  return std::nullopt;
}

std::optional<std::string> file_problem(const fs::path& file) {
  if (file.empty()) return "the path is empty";
  std::error_code error;
  if (fs::is_directory(file, error)) return "is a directory";
  const fs::path folder = file.parent_path();
  return folder_problem(folder.empty() ? fs::path(".") : folder);
}

void write_whole_file(const fs::path& file, std::string_view bytes) {
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (!out) throw std::runtime_error(file.string() + ": cannot write: " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
  const int write_errno = errno;
  if (std::fclose(out) != 0 || !written)
    throw std::runtime_error(file.string() + ": cannot write: " + std::strerror(written ? errno : write_errno));
}

}  // namespace aolab
