#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/usage_error.hpp"
#include "reference/reference_cache.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <optional>

namespace aolab {

namespace {

namespace fs = std::filesystem;

enum class CacheAction { List, Verify, Prune, Clear };

struct CacheArgs {
  CacheAction action = CacheAction::List;
  PruneLimits limits;
};

// "500M", "2G", "1.5G", "4096": bytes, with K, M, G or T for powers of 1024.
std::uintmax_t parse_size(const std::string& option, const std::string& text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  const std::string_view unit(end, text.data() + text.size());
  constexpr std::string_view kUnits = "KMGT";
  const bool known_unit = unit.empty() || (unit.size() == 1 && kUnits.find(unit) != std::string_view::npos);
  if (error != std::errc() || !(value >= 0) || !std::isfinite(value) || !known_unit)
    throw UsageError(option + " expects a size in bytes, optionally with K, M, G or T (500M, 2G), got '" + text + "'");
  const int power = unit.empty() ? 0 : static_cast<int>(kUnits.find(unit)) + 1;
  return static_cast<std::uintmax_t>(std::ldexp(value, 10 * power));
}

CacheClock::duration parse_days(const std::string& option, const std::string& text) {
  double days = -1;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), days);
  if (error != std::errc() || end != text.data() + text.size() || !(days >= 0) || !std::isfinite(days))
    throw UsageError(option + " expects a number of days >= 0, got '" + text + "'");
  return std::chrono::duration_cast<CacheClock::duration>(std::chrono::duration<double, std::ratio<86400>>(days));
}

void declare_cache_options(CLI::App& command, CacheArgs& args) {
  command.add_flag_callback("--verify", [&args] { args.action = CacheAction::Verify; },
                            "checks every entry (header, size, checksum, every value a visibility or the sky marker) and "
                            "names the bad ones, exit code 1 if any");
  command.add_flag_callback("--prune", [&args] { args.action = CacheAction::Prune; },
                            "removes bad entries set aside by a run and stale files, then entries unused for more than "
                            "DAYS days, then the least recently used until the rest fit SIZE");
  command.add_flag_callback("--clear", [&args] { args.action = CacheAction::Clear; }, "removes every entry");
  add_parsed<std::optional<std::uintmax_t>>(
      command, "--max-size", "SIZE", args.limits.max_bytes,
      [](const std::string& text) { return parse_size("--max-size", text); },
      "with --prune: bytes, or with K, M, G or T (500M, 2G)");
  add_parsed<std::optional<CacheClock::duration>>(
      command, "--older-than", "DAYS", args.limits.max_age,
      [](const std::string& text) { return parse_days("--older-than", text); }, "with --prune: days unused");
}

void check_cache_args(const CacheArgs& args, const CLI::App& command) {
  require_at_most_one(command, {"--verify", "--prune", "--clear"});
  const bool limited = args.limits.max_bytes || args.limits.max_age;
  if (args.action == CacheAction::Prune && !limited)
    throw UsageError("--prune needs --max-size SIZE, --older-than DAYS or both");
  if (args.action != CacheAction::Prune && limited)
    throw UsageError("--max-size and --older-than go with --prune");
}

std::string size_text(std::uintmax_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " B";
  const char* const units[] = {"KiB", "MiB", "GiB", "TiB"};
  double value = static_cast<double>(bytes) / 1024;
  int unit = 0;
  for (; value >= 1024 && unit < 3; ++unit) value /= 1024;
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
  return text;
}

std::string time_text(CacheClock::time_point time) {
  const auto system_time = std::chrono::time_point_cast<std::chrono::system_clock::duration>(CacheClock::to_sys(time));
  const std::time_t seconds = std::chrono::system_clock::to_time_t(system_time);
  std::tm local{};
  localtime_r(&seconds, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M", &local);
  return text;
}

std::string entries_text(int count) { return std::to_string(count) + (count == 1 ? " entry" : " entries"); }

struct Tally {
  int count = 0;
  std::uintmax_t bytes = 0;
};

Tally tally(const std::vector<CachedFile>& files, CachedFile::Kind kind) {
  Tally sum;
  for (const CachedFile& file : files)
    if (file.kind == kind) sum = {sum.count + 1, sum.bytes + file.bytes};
  return sum;
}

int list_cache(const fs::path& dir) {
  const std::vector<CachedFile> files = cached_files(dir);
  const Tally entries = tally(files, CachedFile::Kind::Entry);
  std::cout << dir.string() << ": " << entries_text(entries.count) << ", " << size_text(entries.bytes);
  std::optional<CacheClock::time_point> oldest, newest;
  for (const CachedFile& file : files)
    if (file.kind == CachedFile::Kind::Entry) {
      if (!oldest) oldest = file.last_used;
      newest = file.last_used;
    }
  if (oldest) std::cout << "; least recently used " << time_text(*oldest) << ", most recently " << time_text(*newest);
  std::cout << "\n";
  const Tally aside = tally(files, CachedFile::Kind::SetAside), stale = tally(files, CachedFile::Kind::Stale);
  if (aside.count + stale.count > 0)
    std::cout << "  and " << aside.count << " bad set aside, " << stale.count << " stale files ("
              << size_text(aside.bytes + stale.bytes) << "), which --prune removes\n";
  return 0;
}

int verify_cache(const fs::path& dir) {
  int checked = 0, bad = 0;
  for (const CachedFile& file : cached_files(dir)) {
    if (file.kind != CachedFile::Kind::Entry) continue;
    ++checked;
    if (const std::optional<std::string> problem = entry_problem(file.path)) {
      ++bad;
      std::cout << file.path.string() << ": " << *problem << "\n";
    }
  }
  std::cout << dir.string() << ": " << entries_text(checked) << " checked, " << bad << " bad\n";
  return bad > 0 ? 1 : 0;
}

int prune(const fs::path& dir, const PruneLimits& limits) {
  const std::vector<CachedFile> removed = prune_cache(dir, limits);
  std::uintmax_t bytes = 0;
  for (const CachedFile& file : removed) bytes += file.bytes;
  std::cout << "removed " << removed.size() << " files (" << size_text(bytes) << "); ";
  return list_cache(dir);
}

int cache_command(const CacheArgs& parsed, const CLI::App& command) {
  check_cache_args(parsed, command);
  const fs::path dir = reference_cache_dir();
  switch (parsed.action) {
    case CacheAction::List: return list_cache(dir);
    case CacheAction::Verify: return verify_cache(dir);
    case CacheAction::Prune: return prune(dir, parsed.limits);
    case CacheAction::Clear: return prune(dir, {.max_bytes = 0, .max_age = {}});
  }
  return 0;
}

}  // namespace

Command declare_cache(CLI::App& aolab) {
  return declare_command<CacheArgs>(
      aolab, "cache",
      "Lists the reference cache: its entries, their total size and the least and most recent use. The cache is "
      "$AOLAB_CACHE_DIR/reference (default ~/.cache/aolab/reference). Other aolab processes may use the cache meanwhile: they find an "
      "entry whole or not at all.",
      declare_cache_options, cache_command);
}

}  // namespace aolab
