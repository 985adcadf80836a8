// The reference cache folder: entries looked up and stored for a request, bad ones set aside, and
// the listing, checking, pruning and clearing behind `aolab cache`.
//
// Processes sharing the folder need no lock: an entry is written under a unique name and renamed
// into place, so it is whole or absent; a reader reads the file it opened, which a removal leaves
// readable; and an entry that vanishes between being listed and being read, touched or removed
// counts as a miss (or as already removed), never as an error.
#pragma once

#include "image/image.hpp"
#include "reference/cache_entry.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aolab {

// AOLAB_CACHE_DIR, else $XDG_CACHE_HOME/aolab, else $HOME/.cache/aolab; references under reference/.
std::filesystem::path reference_cache_dir();

// The entry file of a cache key in `cache_dir`.
std::filesystem::path cache_entry_file(const std::filesystem::path& cache_dir, std::string_view key);

// The entry's visibility when `file` holds a sound entry for `label`, marking it used; none on a
// miss. A bad entry is a one-line warning naming it and is set aside (moved, not deleted): a miss.
std::optional<Image> load_cached(const std::filesystem::path& file, const EntryLabel& label);
// Stores the entry; a cache that cannot be written is a warning, costing the next run a trace.
void store_cached(const std::filesystem::path& file, const EntryLabel& label, const Image& visibility);

using CacheClock = std::filesystem::file_time_type::clock;

struct CachedFile {
  enum class Kind {
    Entry,     // <key>.entry
    SetAside,  // a bad entry, in set-aside/
    Stale,     // never read: an older aolab's <key>.pfm, or a write interrupted over a day ago
  };
  std::filesystem::path path;
  Kind kind;
  std::uintmax_t bytes;
  CacheClock::time_point last_used;  // the modification time: writing or a hit sets it
};

// Every file of the cache folder, least recently used first; a write in progress is not listed.
std::vector<CachedFile> cached_files(const std::filesystem::path& cache_dir);

// The entry's problem, or none when it is sound (the checks of decode_entry, without a request).
std::optional<std::string> entry_problem(const std::filesystem::path& file);

struct PruneLimits {
  std::optional<std::uintmax_t> max_bytes;     // the entries kept fit in this
  std::optional<CacheClock::duration> max_age;  // since last use
};
// Removes set-aside and stale files, then entries unused for longer than the age, then the least
// recently used ones until the rest fit the size. The files removed.
std::vector<CachedFile> prune_cache(const std::filesystem::path& cache_dir, const PruneLimits& limits);

}  // namespace aolab
