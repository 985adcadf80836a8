// aolab bench as a long job meets it: interrupted, resumed, split into shards and merged, the rows
// at the end must be those of one uninterrupted run. Timings differ from run to run, so rows are
// compared on every cell but the measured times (columns with "_ms") and the clock time.
#include "bench/results_store.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kTechniques = "techniques: {alchemy: " AOLAB_SOURCE_DIR "/configs/alchemy.yaml, sao: " AOLAB_SOURCE_DIR
                                "/configs/sao.yaml}\n";
const std::string kSweep = "name: tiny\nframes: 1\nwarmup: 0\nreference: {rays: 8}\n" + kTechniques +
                           "series: [{name: grid, scenes: {forge: [front]}, sizes: [48x27], grid: {ao.samples: [4, 8]}}]\n";

using StableRow = std::vector<std::pair<std::string, std::string>>;

bool measured(const std::string& column) { return column.find("_ms") != std::string::npos || column == "time"; }

std::vector<StableRow> stable_rows(const fs::path& folder) {
  std::vector<StableRow> rows;
  const ResultsStore store(folder);
  for (const ResultRow& row : store.rows()) {
    StableRow& stable = rows.emplace_back();
    for (const ResultCell& cell : row.cells())
      if (!measured(cell.column)) stable.emplace_back(cell.column, cell.text);
  }
  return rows;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int line_count(const fs::path& file) {
  const std::string text = read_text(file);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

class BenchRun : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("AOLAB_CACHE_DIR", temp_dir().c_str(), 1);
    sweep_ = write_file(temp_dir() / "tiny.yaml", kSweep);
  }

  CommandResult bench(const fs::path& out, const std::string& extra = "") {
    return run_cli("bench " + sweep_.string() + " --no-report --out " + out.string() + " " + extra);
  }

  // The rows of one uninterrupted run, which every other way of running must reproduce.
  std::vector<StableRow> uninterrupted() {
    const fs::path out = temp_dir() / "whole";
    const CommandResult result = bench(out);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return stable_rows(out);
  }

  fs::path sweep_;
};

TEST(BenchResults, RowsRoundTripThroughJsonLines) {
  ResultRow row;
  row.set("name", "a \"quoted\", comma\nand line");
  row.set("ms", 1.25);
  row.set("missing", NAN);
  row.set("count", 3);
  const std::string line = row.json_line();
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  const ResultRow back = ResultRow::from_json_line(line);
  ASSERT_EQ(back.cells().size(), 4u);
  EXPECT_EQ(back.text("name"), "a \"quoted\", comma\nand line");
  EXPECT_FALSE(back.find("name")->number);
  EXPECT_EQ(back.text("ms"), "1.25");
  EXPECT_TRUE(back.find("ms")->number);
  EXPECT_EQ(back.text("missing"), "");
  EXPECT_EQ(back.json_line(), line);
}

// A row as the results.jsonl of earlier versions wrote it: spaces after the colons, numbers at
// 9 digits, a number that is not finite as null, a string that looks like a number.
TEST(BenchResults, RowsOfEarlierFilesStillRead) {
  const ResultRow row = ResultRow::from_json_line(
      R"({"key": "alchemy/forge/front","ao.wall_ms.median": 81.7500001,"err.ao.rmse": 1.25e-05,)"
      R"("ao.gl_ms.median": null,"label": "1.5"})");
  ASSERT_EQ(row.cells().size(), 5u);
  EXPECT_EQ(row.text("ao.wall_ms.median"), "81.7500001");
  EXPECT_EQ(row.text("err.ao.rmse"), "1.25e-05");
  EXPECT_TRUE(row.find("ao.gl_ms.median")->number);
  EXPECT_EQ(row.text("ao.gl_ms.median"), "");
  EXPECT_FALSE(row.find("label")->number);
  EXPECT_EQ(row.text("label"), "1.5");
  EXPECT_THROW(ResultRow::from_json_line(R"({"nested": {"a": 1}})"), std::runtime_error);
  EXPECT_THROW(ResultRow::from_json_line(R"([1, 2])"), std::runtime_error);
  EXPECT_THROW(ResultRow::from_json_line(R"({"torn": 1)"), std::runtime_error);
}

TEST(BenchResults, ATornLastLineIsCutOffAndTheCsvRebuilt) {
  const fs::path folder = temp_dir();
  write_file(folder / "results.jsonl", "{\"key\": \"a\", \"ms\": 1}\n{\"key\": \"b\", \"ms\": 2}\n{\"key\": \"c\", \"m");
  write_file(folder / "results.csv", "key,ms\na,1\nb,2\nc,");
  ResultsStore store(folder);
  ASSERT_EQ(store.rows().size(), 2u);
  EXPECT_TRUE(store.has("b"));
  EXPECT_FALSE(store.has("c"));
  EXPECT_EQ(read_text(folder / "results.csv"), "key,ms\na,1\nb,2\n");
  ResultRow row;
  row.set("key", "c");
  row.set("note", "x, y");
  store.append(row);
  EXPECT_EQ(read_text(folder / "results.csv"), "key,ms,note\na,1,\nb,2,\nc,,\"x, y\"\n");
  EXPECT_EQ(ResultsStore(folder).rows().size(), 3u);
}

TEST(BenchResults, ARowAppendedTwiceIsKeptOnce) {
  const fs::path folder = temp_dir();
  write_file(folder / "results.jsonl", "{\"key\": \"a\", \"ms\": 1}\n{\"key\": \"b\", \"ms\": 2}\n{\"key\": \"a\", \"ms\": 3}\n");
  const ResultsStore store(folder);
  ASSERT_EQ(store.rows().size(), 2u);
  EXPECT_EQ(read_text(folder / "results.jsonl"), "{\"key\": \"a\", \"ms\": 1}\n{\"key\": \"b\", \"ms\": 2}\n");
  EXPECT_EQ(read_text(folder / "results.csv"), "key,ms\na,1\nb,2\n");
}

// The one row of a stability sweep with the given `reference:` spec.
ResultRow bench_stability(const std::string& reference) {
  setenv("AOLAB_CACHE_DIR", temp_dir().c_str(), 1);
  const fs::path sweep = write_file(temp_dir() / "steady.yaml",
                                    "frames: 1\nwarmup: 0\nreference: " + reference +
                                        "\nstability: {measures: [jitter, orbit], frames: 2}\n" + kTechniques +
                                        "series: [{name: a, techniques: [sao], scenes: {forge: [front]}, sizes: [48x27]}]\n");
  const fs::path out = temp_dir() / ("steady-" + std::to_string(reference.size()));
  const CommandResult result = run_cli("bench " + sweep.string() + " --no-report --out " + out.string());
  unsetenv("AOLAB_CACHE_DIR");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  const ResultsStore store(out);
  EXPECT_EQ(store.rows().size(), 1u);
  return store.rows().empty() ? ResultRow{} : store.rows()[0];
}

TEST(BenchStability, RowsCarryTheFlickerTheSweepAsksFor) {
  const ResultRow row = bench_stability("{rays: 4}");
  for (const char* column : {"stability.jitter.flicker", "stability.jitter.reference_flicker", "stability.orbit.flicker",
                             "stability.orbit.error_flicker"}) {
    const ResultCell* cell = row.find(column);
    ASSERT_NE(cell, nullptr) << column;
    EXPECT_TRUE(cell->number && std::isfinite(std::stod(cell->text))) << column << " = " << cell->text;
  }
}

// The truth the flicker is measured against is the sweep's one radius, as the errors' is.
TEST(BenchStability, AReferenceRadiusIsTheFlickersReferenceToo) {
  const ResultRow own = bench_stability("{rays: 4}");
  const ResultRow fixed = bench_stability("{rays: 4, radius: 0.2}");
  EXPECT_EQ(own.text("stability.jitter.flicker"), fixed.text("stability.jitter.flicker"));
  EXPECT_NE(own.text("stability.jitter.reference_flicker"), fixed.text("stability.jitter.reference_flicker"));
}

TEST_F(BenchRun, AReferenceRadiusIsEveryRowsRadius) {
  const std::string series = "series: [{name: own, scenes: {forge: [front]}, sizes: [48x27]}]\n";
  const auto radii = [&](const std::string& reference) {
    const fs::path sweep = write_file(temp_dir() / "radius.yaml", "name: radius\nframes: 1\nwarmup: 0\nreference: " +
                                                                        reference + "\n" + kTechniques + series);
    const fs::path out = temp_dir() / ("radius-" + std::to_string(reference.size()));
    const CommandResult result = run_cli("bench " + sweep.string() + " --no-report --out " + out.string());
    EXPECT_EQ(result.exit_code, 0) << result.output;
    const ResultsStore store(out);
    std::vector<std::string> found;
    for (const ResultRow& row : store.rows()) found.push_back(row.text("radius") + " " + row.text("err.blur.rmse"));
    return found;
  };
  const std::vector<std::string> own = radii("{rays: 8}"), fixed = radii("{rays: 8, radius: 0.5}");
  ASSERT_EQ(own.size(), 2u);
  ASSERT_EQ(fixed.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_FALSE(own[i].starts_with("0.5 ")) << own[i];  // the shipped configs' radii
    EXPECT_TRUE(fixed[i].starts_with("0.5 ")) << fixed[i];
    EXPECT_NE(fixed[i].substr(4), own[i].substr(own[i].find(' ') + 1));  // another reference, another error
  }
}

TEST_F(BenchRun, ARerunAfterATornWriteEndsWithTheSameRows) {
  const std::vector<StableRow> whole = uninterrupted();
  ASSERT_EQ(whole.size(), 4u);
  const fs::path out = temp_dir() / "torn";
  ASSERT_EQ(bench(out).exit_code, 0);
  // As a kill -9 in the middle of writing the second row to both files leaves them.
  const std::string jsonl = read_text(out / "results.jsonl");
  const std::size_t second = jsonl.find('\n') + 1;
  write_file(out / "results.jsonl", jsonl.substr(0, second + 40));
  const std::string csv = read_text(out / "results.csv");
  write_file(out / "results.csv", csv.substr(0, csv.find('\n', csv.find('\n') + 1) + 30));

  const CommandResult resumed = bench(out);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("4 combinations, 1 already done, 3 rendered"), std::string::npos) << resumed.output;
  EXPECT_EQ(stable_rows(out), whole);
  EXPECT_EQ(line_count(out / "results.csv"), 5);
  const CommandResult again = bench(out);
  EXPECT_NE(again.output.find("4 already done, 0 rendered"), std::string::npos) << again.output;
}

TEST_F(BenchRun, KilledAtAnyMomentAndRestartedEndsWithTheSameRows) {
  const std::vector<StableRow> whole = uninterrupted();
  const fs::path out = temp_dir() / "killed";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execl(AOLAB_CLI, AOLAB_CLI, "bench", sweep_.c_str(), "--no-report", "--out", out.c_str(), nullptr);
    _exit(127);
  }
  // Kill it once it has finished a row, or whenever it ends first: the outcome must not depend on when.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (line_count(out / "results.jsonl") < 1 && waitpid(child, nullptr, WNOHANG) == 0 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);

  const CommandResult resumed = bench(out);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(stable_rows(out), whole);
}

TEST_F(BenchRun, ShardsMergeIntoTheRowsOfOneRun) {
  const std::vector<StableRow> whole = uninterrupted();
  const fs::path first = temp_dir() / "shard1", second = temp_dir() / "shard2", merged = temp_dir() / "merged";
  ASSERT_EQ(bench(first, "--shard 1/2").exit_code, 0);
  ASSERT_EQ(bench(second, "--shard 2/2").exit_code, 0);
  EXPECT_EQ(stable_rows(first).size(), 2u);
  const CommandResult merge = run_cli("bench merge " + second.string() + " " + first.string() + " --no-report --out " + merged.string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_NE(merge.output.find("merged 4 of 4 rows"), std::string::npos) << merge.output;
  EXPECT_EQ(stable_rows(merged), whole);
  EXPECT_TRUE(fs::exists(merged / "images/forge-front-48x27/sao.blur.png"));

  const CommandResult twice = run_cli("bench merge " + first.string() + " " + first.string() + " --out " +
                                      (temp_dir() / "twice").string());
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.output.find("is also in"), std::string::npos) << twice.output;
  const CommandResult partial = run_cli("bench merge " + first.string() + " --no-report --out " + (temp_dir() / "half").string());
  EXPECT_EQ(partial.exit_code, 0);
  EXPECT_NE(partial.output.find("2 combinations are missing"), std::string::npos) << partial.output;
}

TEST_F(BenchRun, AFolderHoldsOneSweepAndMergeOneSweepsShards) {
  const fs::path out = temp_dir() / "one";
  ASSERT_EQ(bench(out, "--shard 1/2").exit_code, 0);
  const fs::path other = write_file(temp_dir() / "other.yaml", "frames: 2\n" + kSweep.substr(kSweep.find("warmup")));
  const CommandResult clash = run_cli("bench " + other.string() + " --no-report --shard 2/2 --out " + out.string());
  EXPECT_EQ(clash.exit_code, 2);
  EXPECT_NE(clash.output.find((out / "sweep.json").string() + ": error: this folder holds sweep 'tiny'"),
            std::string::npos) << clash.output;
  const CommandResult wrong_shard = bench(out, "--shard 2/2");
  EXPECT_EQ(wrong_shard.exit_code, 2);
  EXPECT_NE(wrong_shard.output.find("holds shard 1/2"), std::string::npos) << wrong_shard.output;

  const fs::path other_out = temp_dir() / "other";
  ASSERT_EQ(run_cli("bench " + other.string() + " --no-report --shard 2/2 --out " + other_out.string()).exit_code, 0);
  const CommandResult mixed = run_cli("bench merge " + out.string() + " " + other_out.string() + " --out " +
                                      (temp_dir() / "mixed").string());
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.output.find("only shards of one sweep merge"), std::string::npos) << mixed.output;
}

}  // namespace
}  // namespace aolab::test
