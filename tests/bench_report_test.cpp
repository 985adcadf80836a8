// The smoke test CI runs: configs/bench/quick.yaml end to end, rows, charts and report.
#include "bench/results_store.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

double number(const ResultRow& row, const std::string& column) { return std::stod(row.text(column)); }

TEST(BenchReport, TheQuickSweepWritesEveryRowChartAndTheReport) {
  setenv("AOLAB_CACHE_DIR", temp_dir().c_str(), 1);
  const fs::path out = temp_dir() / "quick";
  const CommandResult result = run_cli("bench " AOLAB_SOURCE_DIR "/configs/bench/quick.yaml --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;

  const std::vector<std::string> expected{
      "alchemy|forge|front|160x90|ao.radius=1,ao.samples=4", "alchemy|forge|front|160x90|ao.radius=1,ao.samples=8",
      "sao|forge|front|160x90|ao.radius=1,ao.samples=4",     "sao|forge|front|160x90|ao.radius=1,ao.samples=8",
      "mssao|forge|front|160x90|ao.levels=3",    "mssao|forge|front|320x180|ao.levels=3"};
  const ResultsStore store(out);
  ASSERT_EQ(store.rows().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const ResultRow& row = store.rows()[i];
    EXPECT_EQ(row.text("key"), expected[i]);
    EXPECT_GT(number(row, "ao.wall_ms.median"), 0);
    EXPECT_LE(number(row, "ao.wall_ms.p10"), number(row, "ao.wall_ms.median"));
    EXPECT_GE(number(row, "ao.wall_ms.p90"), number(row, "ao.wall_ms.median"));
    EXPECT_GT(number(row, "err.ao.pixels"), 0);
    EXPECT_GT(number(row, "err.blur.rmse"), 0);
    EXPECT_LT(number(row, "err.blur.rmse"), 0.5);
    EXPECT_EQ(row.text("ref.rays"), "16");
    EXPECT_NE(row.text("renderer").find("llvmpipe"), std::string::npos);
    EXPECT_FALSE(row.text("git").empty());
  }
  EXPECT_EQ(store.rows()[0].text("radius"), "1");
  EXPECT_EQ(store.rows()[2].text("radius"), "1");  // the series sets one radius for both
  EXPECT_EQ(store.rows()[4].text("radius"), "0.811");  // configs/mssao.yaml's base
  EXPECT_GT(number(store.rows()[4], "ao.level_2.wall_ms.median"), 0);

  const std::string csv = read_text(out / "results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  for (const char* chart : {"speed-accuracy-forge-front-160x90-reference-R-1-m.png", "time-vs-samples.png", "time-vs-resolution.png",
                            "mssao-levels.png", "images-forge-front-160x90.png", "images-forge-front-320x180.png"})
    EXPECT_GT(fs::file_size(out / "charts" / chart), 10000u) << chart;
  const std::string html = read_text(out / "report.html");
  const std::string body = html.substr(html.find("<tbody>"));
  const std::regex row_start("<tr>");
  EXPECT_EQ(std::distance(std::sregex_iterator(body.begin(), body.end(), row_start), std::sregex_iterator()), 6);
  for (const char* text : {"ao.samples=4", "ao.samples=8", "ao.levels=3", "160x90", "320x180", "Pareto front",
                           "Most accurate technique per budget", "<h3>320x180, reference R 0.811 m</h3>",
                           "<th>ssim (final)</th>", "<th>final rmse</th>"})  // named as declared
    EXPECT_NE(html.find(text), std::string::npos) << text;

  const CommandResult again = run_cli("report " + out.string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  const CommandResult recommended = run_cli("recommend --budget-ms 1000 " + out.string());
  EXPECT_EQ(recommended.exit_code, 0) << recommended.output;
  EXPECT_EQ(recommended.output.substr(0, 44), "within 1000 ms: mssao (ao.levels=3), rmse 0.") << recommended.output;
}

}  // namespace
}  // namespace aolab::test
