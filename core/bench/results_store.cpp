#include "bench/results_store.hpp"

#include "io/durable_file.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace aolab {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csv_line(const std::vector<std::string>& columns, const ResultRow* row) {
  std::string line;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) line += ',';
    line += csv_field(row ? row->text(columns[i]) : columns[i]);
  }
  return line + "\n";
}

std::string read_whole(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

ResultsStore::ResultsStore(std::filesystem::path folder, std::string name)
    : folder_(std::move(folder)), name_(std::move(name)) {
  std::filesystem::create_directories(folder_);
  read_jsonl();
  for (const ResultRow& row : rows_) add_columns(row);
  rewrite_csv();
}

void ResultsStore::read_jsonl() {
  if (!std::filesystem::exists(jsonl_file())) return;
  std::string text = read_whole(jsonl_file());
  const std::size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (complete < text.size()) {
    std::filesystem::resize_file(jsonl_file(), complete);
    text.resize(complete);
  }
  // Two runs into one folder, before folders were locked, could append a row twice: the first stays.
  std::string kept;
  std::size_t start = 0;
  for (int line = 1; start < text.size(); ++line) {
    const std::size_t end = text.find('\n', start);
    const std::string json = text.substr(start, end - start);
    try {
      ResultRow row = ResultRow::from_json_line(json);
      if (!has(row.text("key"))) {
        rows_.push_back(std::move(row));
        kept += json + "\n";
      }
    } catch (const std::runtime_error& error) {
      throw std::runtime_error(jsonl_file().string() + ":" + std::to_string(line) + ": " + error.what());
    }
    start = end + 1;
  }
  if (kept.size() < text.size()) replace_durably(jsonl_file(), kept);
}

bool ResultsStore::has(std::string_view key) const {
  return std::any_of(rows_.begin(), rows_.end(), [&](const ResultRow& row) { return row.text("key") == key; });
}

bool ResultsStore::add_columns(const ResultRow& row) {
  bool grew = false;
  for (const ResultCell& cell : row.cells())
    if (std::find(columns_.begin(), columns_.end(), cell.column) == columns_.end()) {
      columns_.push_back(cell.column);
      grew = true;
    }
  return grew;
}

void ResultsStore::rewrite_csv() const {
  std::string text = columns_.empty() ? "" : csv_line(columns_, nullptr);
  for (const ResultRow& row : rows_) text += csv_line(columns_, &row);
  replace_durably(csv_file(), text);
}

void ResultsStore::append(ResultRow row) {
  append_durably(jsonl_file(), row.json_line() + "\n");
  rows_.push_back(std::move(row));
  if (add_columns(rows_.back())) rewrite_csv();
  else append_durably(csv_file(), csv_line(columns_, &rows_.back()));
}

}  // namespace aolab
