#include "bench/folder_lock.hpp"

#include "io/config_error.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace aolab {
namespace {

std::string read_holder(int descriptor) {
  char text[32] = {};
  const ssize_t length = ::pread(descriptor, text, sizeof text - 1, 0);
  return length > 0 ? std::string(text, static_cast<std::size_t>(length)) : "unknown";
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& folder) {
  const std::filesystem::path file = folder / ".lock";
  const SourceLocation location{file.string(), 0, 0, {}};
  descriptor_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (descriptor_ < 0) throw ConfigError(location, std::string("cannot open the folder's lock: ") + std::strerror(errno));
  if (::flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = read_holder(descriptor_);
    ::close(descriptor_);
    throw ConfigError(location, "another 'aolab bench' (pid " + holder +
                                    ") is writing to this folder: wait for it to finish, or give another --out");
  }
  if (::ftruncate(descriptor_, 0) == 0) ::dprintf(descriptor_, "%d", ::getpid());  // for the other run's message
}

FolderLock::~FolderLock() { ::close(descriptor_); }

}  // namespace aolab
