// A sweep folder's results: DIR/results.jsonl, the record, and DIR/results.csv, the same rows as a
// table. Each row is on disk in both before append returns, so a sweep killed at any moment keeps
// every row it finished.
#pragma once

#include "bench/result_row.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {

class ResultsStore {
 public:
  // Reads the rows already in results.jsonl, each key once (a repeat is dropped from the file). A
  // last line without its newline, from a kill while writing it, is cut off; results.csv is
  // rewritten from the rows, which also mends a torn CSV.
  // `name` names the files: DIR/<name>.jsonl and DIR/<name>.csv (aolab tune keeps "evaluations").
  explicit ResultsStore(std::filesystem::path folder, std::string name = "results");

  const std::vector<ResultRow>& rows() const { return rows_; }
  bool has(std::string_view key) const;  // a row with this "key" cell
  void append(ResultRow row);

  std::filesystem::path jsonl_file() const { return folder_ / (name_ + ".jsonl"); }
  std::filesystem::path csv_file() const { return folder_ / (name_ + ".csv"); }

 private:
  void read_jsonl();
  bool add_columns(const ResultRow& row);  // true when the CSV header grew
  void rewrite_csv() const;

  std::filesystem::path folder_;
  std::string name_;
  std::vector<ResultRow> rows_;
  std::vector<std::string> columns_;  // the CSV header: every column of every row, in order of appearance
};

}  // namespace aolab
