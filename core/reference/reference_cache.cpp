#include "reference/reference_cache.hpp"

#include "io/private_folder.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace aolab {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kEntryExtension = ".entry";
constexpr std::string_view kPartialMark = ".partial-";
constexpr std::string_view kSetAsideFolder = "set-aside";
constexpr auto kAbandonedWriteAge = std::chrono::hours(24);

// The whole file, or none when it cannot be opened (it vanished: a miss).
std::optional<std::string> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  std::string bytes(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));  // shorter if truncated meanwhile: decoding says so
  return bytes;
}

std::string key_of(const fs::path& file) { return file.stem().string(); }

// Moved into set-aside/ under a name no other process uses; gone already is fine.
fs::path set_aside(const fs::path& file) {
  const fs::path folder = file.parent_path() / kSetAsideFolder;
  const fs::path aside = folder / (file.filename().string() + "." + std::to_string(getpid()) + "-" +
                                   std::to_string(std::chrono::system_clock::now().time_since_epoch().count()));
  std::error_code ignored;
  fs::create_directories(folder, ignored);
  fs::rename(file, aside, ignored);
  return aside;
}

void write_all(int fd, std::string_view bytes, const fs::path& file) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0 && errno == EINTR) continue;
    if (written < 0) throw std::runtime_error(file.string() + ": cannot write: " + std::strerror(errno));
    bytes.remove_prefix(static_cast<std::size_t>(written));
  }
}

// Written under a unique name beside `file` (mkstemp: concurrent writers never share one) and
// renamed into place.
void write_atomically(const fs::path& file, std::string_view bytes) {
  std::string partial = file.string() + std::string(kPartialMark) + "XXXXXX";
  const int fd = ::mkstemp(partial.data());
  if (fd < 0) throw std::runtime_error(file.parent_path().string() + ": cannot write: " + std::strerror(errno));
  try {
    write_all(fd, bytes, partial);
    if (::close(fd) != 0) throw std::runtime_error(partial + ": cannot write: " + std::strerror(errno));
    ::chmod(partial.c_str(), 0644);  // mkstemp's 0600 would keep a shared cache from its other users
    fs::rename(partial, file);
  } catch (...) {
    ::close(fd);
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw;
  }
}

std::optional<CachedFile::Kind> kind_of(const fs::directory_entry& item, CacheClock::time_point now) {
  const std::string name = item.path().filename().string();
  if (name.find(kPartialMark) != std::string::npos)
    return now - item.last_write_time() > kAbandonedWriteAge ? std::optional(CachedFile::Kind::Stale) : std::nullopt;
  if (item.path().extension() == kEntryExtension) return CachedFile::Kind::Entry;
  if (item.path().extension() == ".pfm") return CachedFile::Kind::Stale;
  return std::nullopt;
}

// The files of one folder; ones that vanish while listed are left out.
void list_folder(const fs::path& folder, bool set_aside_folder, std::vector<CachedFile>& files) {
  std::error_code error;
  const CacheClock::time_point now = CacheClock::now();
  for (const fs::directory_entry& item : fs::directory_iterator(folder, error)) {
    if (!item.is_regular_file(error)) continue;
    const std::optional<CachedFile::Kind> kind = set_aside_folder ? CachedFile::Kind::SetAside : kind_of(item, now);
    const std::uintmax_t bytes = item.file_size(error);
    const CacheClock::time_point used = item.last_write_time(error);
    if (kind && !error) files.push_back({item.path(), *kind, bytes, used});
  }
}

bool remove_file(const CachedFile& file) {
  std::error_code error;
  return fs::remove(file.path, error);  // false: another process removed it first
}

}  // namespace

fs::path reference_cache_dir() {
  if (const char* dir = std::getenv("AOLAB_CACHE_DIR"); dir && *dir) return fs::path(dir) / "reference";
  if (const char* dir = std::getenv("XDG_CACHE_HOME"); dir && *dir) return fs::path(dir) / "aolab" / "reference";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "aolab" / "reference";
  return private_folder() / "reference";  // not the shared temp folder, where others could plant entries
}

fs::path cache_entry_file(const fs::path& cache_dir, std::string_view key) {
  return cache_dir / (std::string(key) + std::string(kEntryExtension));
}

std::optional<Image> load_cached(const fs::path& file, const EntryLabel& label) {
  const std::optional<std::string> bytes = read_bytes(file);
  if (!bytes) return std::nullopt;
  auto decoded = decode_entry(*bytes, key_of(file), &label);
  if (auto* problem = std::get_if<EntryProblem>(&decoded)) {
    const fs::path aside = set_aside(file);
    std::cerr << "aolab: warning: " << file.string() << ": bad reference cache entry (" << problem->what
              << "); moved to " << aside.string() << ", tracing again\n";
    return std::nullopt;
  }
  std::error_code ignored;
  fs::last_write_time(file, CacheClock::now(), ignored);  // what --prune keeps longest
  return std::get<Image>(std::move(decoded));
}

void store_cached(const fs::path& file, const EntryLabel& label, const Image& visibility) {
  try {
    fs::create_directories(file.parent_path());
    write_atomically(file, encode_entry(label, visibility));
    std::error_code ignored;
    fs::remove(fs::path(file).replace_extension(".pfm"), ignored);  // an older aolab's entry for the key
  } catch (const std::exception& error) {
    std::cerr << "aolab: warning: the reference was not cached: " << error.what() << "\n";
  }
}

std::vector<CachedFile> cached_files(const fs::path& cache_dir) {
  std::vector<CachedFile> files;
  list_folder(cache_dir, false, files);
  list_folder(cache_dir / kSetAsideFolder, true, files);
  std::sort(files.begin(), files.end(), [](const CachedFile& a, const CachedFile& b) { return a.last_used < b.last_used; });
  return files;
}

std::optional<std::string> entry_problem(const fs::path& file) {
  const std::optional<std::string> bytes = read_bytes(file);
  if (!bytes) return "cannot be read";
  const auto decoded = decode_entry(*bytes, key_of(file));
  if (const auto* problem = std::get_if<EntryProblem>(&decoded)) return problem->what;
  return std::nullopt;
}

std::vector<CachedFile> prune_cache(const fs::path& cache_dir, const PruneLimits& limits) {
  std::vector<CachedFile> removed;
  std::vector<CachedFile> entries;
  for (CachedFile& file : cached_files(cache_dir)) {
    if (file.kind != CachedFile::Kind::Entry) {
      if (remove_file(file)) removed.push_back(std::move(file));
    } else {
      entries.push_back(std::move(file));
    }
  }
  std::uintmax_t kept_bytes = 0;
  for (const CachedFile& entry : entries) kept_bytes += entry.bytes;
  const CacheClock::time_point now = CacheClock::now();
  for (CachedFile& entry : entries) {  // least recently used first
    const bool too_old = limits.max_age && now - entry.last_used > *limits.max_age;
    const bool too_big = limits.max_bytes && kept_bytes > *limits.max_bytes;
    if (!too_old && !too_big) continue;
    kept_bytes -= entry.bytes;
    if (remove_file(entry)) removed.push_back(std::move(entry));
  }
  return removed;
}

}  // namespace aolab
