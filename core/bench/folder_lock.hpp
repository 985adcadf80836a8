// One `aolab bench` at a time per results folder: two would each render every missing row and
// append it, doubling the rows and tearing the CSV.
#pragma once

#include <filesystem>

namespace aolab {

// Holds an exclusive flock on DIR/.lock while it lives; the kernel drops it when the process
// ends, however it ends, so a killed run leaves no stale lock.
class FolderLock {
 public:
  // Throws a ConfigError located at DIR/.lock, naming the holder's pid, when another process holds it.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int descriptor_ = -1;
};

}  // namespace aolab
