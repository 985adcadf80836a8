#include "io/durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace aolab {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const char* what) {
  throw std::runtime_error(file.string() + ": cannot " + what + ": " + std::strerror(errno));
}

void write_and_sync(const std::filesystem::path& file, std::string_view text, int flags) {
  const int fd = ::open(file.c_str(), flags | O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) fail(file, "open for writing");
  while (!text.empty()) {
    const ssize_t written = ::write(fd, text.data(), text.size());
    if (written < 0 && errno == EINTR) continue;
    if (written < 0) {
      ::close(fd);
      fail(file, "write");
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail(file, "sync");
  }
  ::close(fd);
}

}  // namespace

void append_durably(const std::filesystem::path& file, std::string_view text) { write_and_sync(file, text, O_APPEND); }

void replace_durably(const std::filesystem::path& file, std::string_view text) {
  std::filesystem::path aside = file;
  aside += ".tmp";
  write_and_sync(aside, text, O_TRUNC);
  std::filesystem::rename(aside, file);
}

}  // namespace aolab
