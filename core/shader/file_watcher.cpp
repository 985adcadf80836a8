#include "shader/file_watcher.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>

namespace aolab {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

namespace {

// Every way a file in the folder can be written, replaced or removed, and the folder itself going.
constexpr std::uint32_t kFolderEvents =
    IN_CLOSE_WRITE | IN_CREATE | IN_DELETE | IN_MOVED_FROM | IN_MOVED_TO | IN_DELETE_SELF | IN_MOVE_SELF;
// An editor's save is several events a few milliseconds apart; they are gathered until this long
// passes without one, but no longer than the limit.
constexpr milliseconds kBurstQuiet{30};
constexpr milliseconds kBurstLimit{300};
constexpr milliseconds kPollInterval{100};  // for files no inotify watch covers

fs::path resolved_folder(const fs::path& file) {
  const fs::path folder = fs::absolute(file).lexically_normal().parent_path();
  std::error_code error;
  fs::path resolved = fs::weakly_canonical(folder, error);
  return error ? folder : resolved;
}

}  // namespace

FileWatcher::FileWatcher() : inotify_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {}

FileWatcher::~FileWatcher() {
  if (inotify_ >= 0) close(inotify_);
}

void FileWatcher::set_files(const std::vector<fs::path>& files) {
  files_.clear();
  for (const fs::path& given : files) {
    if (std::any_of(files_.begin(), files_.end(), [&](const File& f) { return f.given == given; })) continue;
    File file{given, resolved_folder(given), given.filename(), true, std::nullopt};
    file.last = signature_of(file);
    files_.push_back(std::move(file));
  }
  for (auto folder = watch_of_folder_.begin(); folder != watch_of_folder_.end();) {
    const bool needed =
        std::any_of(files_.begin(), files_.end(), [&](const File& f) { return f.folder == folder->first; });
    if (needed) {
      ++folder;
      continue;
    }
    inotify_rm_watch(inotify_, folder->second);
    folder_of_watch_.erase(folder->second);
    folder = watch_of_folder_.erase(folder);
  }
  watch_folders();
  for (File& file : files_) file.polled = !watched(file);
}

std::vector<fs::path> FileWatcher::changed(milliseconds timeout) {
  interrupted_ = false;
  Hits hits(files_.size(), false);
  const auto none = [&] { return std::none_of(hits.begin(), hits.end(), [](bool hit) { return hit; }); };
  const Clock::time_point deadline = Clock::now() + timeout;
  collect(hits);
  while (none() && !interrupted_) {
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left <= milliseconds::zero()) break;
    wait_for_events(any_polled() ? std::min(left, kPollInterval) : left);
    collect(hits);
  }
  if (!none()) gather_burst(hits);
  std::vector<fs::path> changed;
  for (std::size_t i = 0; i < files_.size(); ++i)
    if (hits[i]) changed.push_back(files_[i].given);
  return changed;
}

std::optional<FileWatcher::Signature> FileWatcher::signature_of(const File& file) {
  const fs::path path = file.folder / file.name;
  std::error_code error;
  const fs::file_time_type modified = fs::last_write_time(path, error);
  if (error) return std::nullopt;
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) return std::nullopt;
  return Signature{modified, size};
}

// A folder that is missing now is tried again on every collect, so it is watched once it reappears.
void FileWatcher::watch_folders() {
  if (inotify_ < 0) return;
  for (const File& file : files_) {
    if (watched(file)) continue;
    const int watch = inotify_add_watch(inotify_, file.folder.c_str(), kFolderEvents);
    if (watch < 0) continue;
    watch_of_folder_[file.folder] = watch;
    folder_of_watch_[watch] = file.folder;
  }
}

// The folder was deleted or moved away: its files count as changed and are polled from now on.
void FileWatcher::lose_folder(int watch, Hits& hits) {
  const auto folder = folder_of_watch_.find(watch);
  if (folder == folder_of_watch_.end()) return;
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (files_[i].folder != folder->second) continue;
    hits[i] = true;
    files_[i].polled = true;
    files_[i].last = signature_of(files_[i]);
  }
  inotify_rm_watch(inotify_, watch);  // a moved folder is still watched where it went
  watch_of_folder_.erase(folder->second);
  folder_of_watch_.erase(folder);
}

void FileWatcher::read_events(Hits& hits) {
  if (inotify_ < 0) return;
  alignas(inotify_event) std::array<char, 16384> buffer;
  for (ssize_t length; (length = read(inotify_, buffer.data(), buffer.size())) > 0;) {
    for (ssize_t offset = 0; offset < length;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer.data() + offset);
      offset += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
      if (event->mask & IN_Q_OVERFLOW) std::fill(hits.begin(), hits.end(), true);
      if (event->mask & (IN_DELETE_SELF | IN_MOVE_SELF | IN_IGNORED)) lose_folder(event->wd, hits);
      const auto folder = folder_of_watch_.find(event->wd);
      if (folder == folder_of_watch_.end() || event->len == 0) continue;
      const fs::path name = event->name;
      for (std::size_t i = 0; i < files_.size(); ++i)
        if (files_[i].folder == folder->second && files_[i].name == name) hits[i] = true;
    }
  }
}

// Polled files are compared once more after their folder is watched again, so that a change made
// before the watch began is not lost.
void FileWatcher::collect(Hits& hits) {
  read_events(hits);
  watch_folders();
  for (std::size_t i = 0; i < files_.size(); ++i) {
    File& file = files_[i];
    if (!file.polled) continue;
    const std::optional<Signature> now = signature_of(file);
    if (now != file.last) hits[i] = true;
    file.last = now;
    file.polled = !watched(file);
  }
}

void FileWatcher::gather_burst(Hits& hits) {
  const Clock::time_point limit = Clock::now() + kBurstLimit;
  bool more = true;
  while (more && !interrupted_ && Clock::now() < limit) {
    more = wait_for_events(kBurstQuiet);
    collect(hits);
  }
}

bool FileWatcher::wait_for_events(milliseconds wait) {
  pollfd events{inotify_, POLLIN, 0};
  const int ready = poll(&events, inotify_ >= 0 ? 1 : 0, static_cast<int>(wait.count()));
  if (ready < 0 && errno == EINTR) interrupted_ = true;
  return ready > 0;
}

bool FileWatcher::any_polled() const {
  return std::any_of(files_.begin(), files_.end(), [](const File& file) { return file.polled; });
}

}  // namespace aolab
