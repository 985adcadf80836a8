// Watches files for changes through inotify on their folders (so saves by rename, and files
// deleted and made again, are seen); falls back to polling mtime and size where a folder cannot be
// watched (no inotify, or the folder is missing until it reappears).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

namespace aolab {

class FileWatcher {
 public:
  FileWatcher();
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  void set_files(const std::vector<std::filesystem::path>& files);  // replaces the watched set
  // The watched files that changed since the last call, named as set_files named them; waits up
  // to `timeout` for the first change (0: does not block), then briefly gathers the burst that
  // follows (an editor's save). A signal interrupting the wait ends it early.
  std::vector<std::filesystem::path> changed(std::chrono::milliseconds timeout);

 private:
  // What polling compares: absent, or the modification time and size.
  struct Signature {
    std::filesystem::file_time_type modified;
    std::uintmax_t size = 0;
    bool operator==(const Signature&) const = default;
  };
  struct File {
    std::filesystem::path given;
    std::filesystem::path folder;  // absolute, symlinks resolved
    std::filesystem::path name;
    bool polled = true;            // while no inotify watch covers its folder
    std::optional<Signature> last;  // as last polled
  };
  using Hits = std::vector<bool>;  // by index into files_

  static std::optional<Signature> signature_of(const File& file);
  void watch_folders();
  bool watched(const File& file) const { return watch_of_folder_.contains(file.folder); }
  void lose_folder(int watch, Hits& hits);
  void read_events(Hits& hits);
  void collect(Hits& hits);
  void gather_burst(Hits& hits);
  // False when `wait` passed with nothing to read, or a signal interrupted it.
  bool wait_for_events(std::chrono::milliseconds wait);
  bool any_polled() const;

  int inotify_ = -1;  // -1 without inotify: every file is polled
  bool interrupted_ = false;
  std::vector<File> files_;
  std::map<std::filesystem::path, int> watch_of_folder_;
  std::map<int, std::filesystem::path> folder_of_watch_;
};

}  // namespace aolab
