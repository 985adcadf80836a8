// The reference cache trusts nothing it reads: planted bad entries are set aside and traced again,
// and `aolab cache` lists, verifies, prunes and clears. Each test has a cache folder of its own.
#include "image/image.hpp"
#include "metrics/error_metrics.hpp"
#include "reference/cache_entry.hpp"
#include "reference/reference_cache.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <thread>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = std::string(AOLAB_SOURCE_DIR) + "/configs/bench/study/alchemy.yaml";  // r 1 m
const std::string kReference = "reference " + kConfig + " --size 64x36 --rays 32";
const ReferenceSettings kSettings{.rays = 32, .radius = 1.0f};

std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const fs::path& file, const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; }

std::vector<fs::path> files_in(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ignored;
  for (const fs::directory_entry& item : fs::directory_iterator(folder, ignored))
    if (item.is_regular_file()) files.push_back(item.path());
  return files;
}

class ReferenceCache : public ::testing::Test {
 protected:
  void SetUp() override { setenv("AOLAB_CACHE_DIR", cache_.c_str(), 1); }
  void TearDown() override { unsetenv("AOLAB_CACHE_DIR"); }

  // Runs `aolab reference` into a fresh folder: its output and the reference it wrote.
  std::pair<CommandResult, Image> reference() {
    const fs::path out = temp_dir();
    const CommandResult result = run_cli(kReference + " --out " + out.string());
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return {result, result.exit_code == 0 ? read_pfm(out / "reference.pfm") : Image{}};
  }

  const fs::path cache_ = temp_dir();
  const fs::path entries_ = cache_ / "reference";
};

// A tiny entry, as a trace of `width` x `height` would store it.
fs::path plant_entry(const fs::path& folder, const std::string& key, float value, int width = 64, int height = 36) {
  fs::create_directories(folder);
  const Image image{width, height, 1, std::vector<float>(static_cast<std::size_t>(width) * height, value)};
  const fs::path file = cache_entry_file(folder, key);
  write_bytes(file, encode_entry(entry_label(key, kSettings, width, height), image));
  return file;
}

TEST_F(ReferenceCache, EveryBadEntryIsSetAsideAndTracedAgainToTheColdTrace) {
  const auto [cold_run, cold] = reference();
  ASSERT_EQ(files_in(entries_).size(), 1u);
  const fs::path entry = files_in(entries_)[0];
  const std::string key = entry.stem().string();
  const std::string sound = file_bytes(entry);
  // The test rebuilds the label the command wrote: planted entries below differ from it only as named.
  ASSERT_EQ(sound, encode_entry(entry_label(key, kSettings, 64, 36), cold));

  std::string flipped = sound;
  for (std::size_t i = flipped.size() / 2; i < flipped.size() / 2 + 64; ++i) flipped[i] = static_cast<char>(~flipped[i]);
  Image out_of_range = cold;
  out_of_range.pixels[100] = 3.4e38f;
  const Image smaller{32, 18, 1, std::vector<float>(32 * 18, 0.5f)};
  const std::vector<std::pair<std::string, std::string>> bad_entries = {
      {flipped, "checksum mismatch"},
      {sound.substr(0, 986), "truncated: "},
      {encode_entry(entry_label(key, kSettings, 32, 18), smaller), "computed for another request"},
      {encode_entry(entry_label(key, kSettings, 64, 36), out_of_range), "pixel 100 is 3.39999995e+38, not a visibility"},
  };
  for (const auto& [bytes, problem] : bad_entries) {
    write_bytes(entry, bytes);
    const auto [run, traced] = reference();
    EXPECT_TRUE(contains(run.output, "aolab: warning: " + entry.string() + ": bad reference cache entry (" + problem))
        << run.output;
    EXPECT_FALSE(contains(run.output, "cache hit")) << run.output;
    EXPECT_EQ(traced.pixels, cold.pixels) << problem;  // bit for bit
    EXPECT_EQ(file_bytes(entry), sound) << problem;    // stored again, sound
  }
  EXPECT_EQ(files_in(entries_ / "set-aside").size(), bad_entries.size());  // moved, not deleted
  const auto [hit, cached] = reference();
  EXPECT_TRUE(contains(hit.output, "reference: cache hit")) << hit.output;
  EXPECT_EQ(cached.pixels, cold.pixels);
}

TEST_F(ReferenceCache, AnOlderAolabsEntryIsNeverReadAndIsReplacedOnce) {
  const auto [cold_run, cold] = reference();
  const fs::path entry = files_in(entries_)[0];
  const fs::path legacy = fs::path(entry).replace_extension(".pfm");
  Image garbage = cold;
  for (float& value : garbage.pixels) value = 3.4e38f;
  write_pfm(legacy, garbage);
  fs::remove(entry);
  const auto [run, traced] = reference();
  EXPECT_FALSE(contains(run.output, "cache hit")) << run.output;
  EXPECT_EQ(traced.pixels, cold.pixels);
  EXPECT_FALSE(fs::exists(legacy));
}

// The screen-space limit is cached beside the reference: neither is ever served for the other.
TEST(CacheEntry, AReferenceIsNeverTakenForTheScreenSpaceLimit) {
  const Image image{2, 1, 1, {0.5f, kNoGeometry}};
  ReferenceSettings limit = kSettings;
  limit.occluders = Occluders::ScreenSpace;
  const EntryLabel reference_label = entry_label("00000000000000c0", kSettings, 2, 1);
  const EntryLabel limit_label = entry_label("00000000000000c0", limit, 2, 1);
  const std::string entry = encode_entry(reference_label, image);
  const auto as_limit = decode_entry(entry, "00000000000000c0", &limit_label);
  ASSERT_TRUE(std::holds_alternative<EntryProblem>(as_limit));
  EXPECT_EQ(std::get<EntryProblem>(as_limit).what, "computed for another request (reference, size 2x1, rays 32)");
  const auto as_reference = decode_entry(entry, "00000000000000c0", &reference_label);
  ASSERT_TRUE(std::holds_alternative<Image>(as_reference));
  EXPECT_EQ(std::get<Image>(as_reference).pixels, image.pixels);
}

TEST_F(ReferenceCache, AnEntryThatVanishedIsAMissWithoutAWarning) {
  testing::internal::CaptureStderr();
  EXPECT_FALSE(load_cached(cache_entry_file(entries_, "0123456789abcdef"), entry_label("0123456789abcdef", kSettings, 64, 36)));
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST_F(ReferenceCache, ListAndVerifyNameEveryBadEntry) {
  for (int i = 0; i < 5; ++i) plant_entry(entries_, "00000000000000a" + std::to_string(i), 0.5f);
  const fs::path bad = plant_entry(entries_, "00000000000000b0", 0.5f);
  std::string bytes = file_bytes(bad);
  bytes[bytes.size() / 2] ^= 0x40;
  write_bytes(bad, bytes);

  const CommandResult list = run_cli("cache");
  EXPECT_EQ(list.exit_code, 0) << list.output;
  EXPECT_TRUE(contains(list.output, entries_.string() + ": 6 entries, ")) << list.output;
  EXPECT_TRUE(contains(list.output, "least recently used ")) << list.output;

  const CommandResult verify = run_cli("cache --verify");
  EXPECT_EQ(verify.exit_code, 1) << verify.output;
  EXPECT_EQ(verify.output, bad.string() + ": checksum mismatch: the data changed after it was written\n" +
                               entries_.string() + ": 6 entries checked, 1 bad\n");
  fs::remove(bad);
  EXPECT_EQ(run_cli("cache --verify").exit_code, 0);
}

TEST_F(ReferenceCache, PruneKeepsTheMostRecentlyUsedEntriesWithinTheSize) {
  const auto now = CacheClock::now();
  std::vector<fs::path> planted;
  for (int i = 0; i < 10; ++i) {
    planted.push_back(plant_entry(entries_, "000000000000000" + std::to_string(i), 0.25f));
    fs::last_write_time(planted.back(), now - std::chrono::hours(10 - i));  // the last is the newest
  }
  const std::uintmax_t entry_bytes = fs::file_size(planted[0]);
  const CommandResult pruned = run_cli("cache --prune --max-size " + std::to_string(entry_bytes * 7 / 2));
  EXPECT_EQ(pruned.exit_code, 0) << pruned.output;
  EXPECT_TRUE(contains(pruned.output, "removed 7 files")) << pruned.output;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(fs::exists(planted[i]), i >= 7) << i;

  fs::last_write_time(planted[7], now - std::chrono::hours(24 * 10));
  EXPECT_EQ(run_cli("cache --prune --older-than 5").exit_code, 0);
  EXPECT_FALSE(fs::exists(planted[7]));
  EXPECT_TRUE(fs::exists(planted[8]));

  const CommandResult cleared = run_cli("cache --clear");
  EXPECT_EQ(cleared.exit_code, 0) << cleared.output;
  EXPECT_TRUE(contains(cleared.output, "removed 2 files")) << cleared.output;
  EXPECT_TRUE(files_in(entries_).empty());
}

// Runs sharing the cache while it is cleared over and over: each finds an entry whole or not at
// all, so none warns and every one gives the cold trace's bytes.
TEST_F(ReferenceCache, RunsSharingTheCacheStaySoundWhileItIsCleared) {
  const auto [cold_run, cold] = reference();
  std::atomic<int> running = 4;
  std::vector<std::pair<CommandResult, Image>> results(4);
  std::vector<std::thread> runs;
  for (auto& result : results)
    runs.emplace_back([&] {
      result = reference();
      --running;
    });
  int clears = 0;
  for (; running > 0; ++clears) EXPECT_EQ(run_cli("cache --clear").exit_code, 0);
  for (std::thread& run : runs) run.join();
  EXPECT_GT(clears, 0);
  for (const auto& [run, traced] : results) {
    EXPECT_FALSE(contains(run.output, "warning")) << run.output;
    EXPECT_EQ(traced.pixels, cold.pixels);
  }
}

TEST_F(ReferenceCache, BadArgumentsAreOneLineWithExitCode2) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"cache --prune", "aolab: --prune needs --max-size SIZE, --older-than DAYS or both\n"},
      {"cache --max-size 1G", "aolab: --max-size and --older-than go with --prune\n"},
      {"cache --prune --max-size 5X",
       "aolab: --max-size expects a size in bytes, optionally with K, M, G or T (500M, 2G), got '5X'\n"},
      {"cache --prune --older-than -1", "aolab: --older-than expects a number of days >= 0, got '-1'\n"},
      {"cache --verify --clear", "aolab: 'cache' takes one of --verify, --prune and --clear, got --clear as well\n"},
      {"cache --list", "aolab: unknown option '--list' for 'cache'\n"},
  };
  for (const auto& [arguments, message] : cases) {
    const CommandResult result = run_cli(arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments;
    EXPECT_EQ(result.output, message) << arguments;
  }
}

}  // namespace
}  // namespace aolab::test
