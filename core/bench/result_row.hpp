// One finished combination as results.jsonl and results.csv store it: named cells in a fixed
// order, each a string or a number. Column names are flat and dotted ("ao.wall_ms.median").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace aolab {

struct ResultCell {
  std::string column;
  std::string text;  // numbers as "%.9g"; empty for a number that is not finite
  bool number = false;
};

class ResultRow {
 public:
  void set(std::string column, std::string text);
  void set(std::string column, double value);
  void set(std::string column, int value) { set(std::move(column), static_cast<double>(value)); }
  void set(std::string column, const char* text) { set(std::move(column), std::string(text)); }

  const std::vector<ResultCell>& cells() const { return cells_; }
  const ResultCell* find(std::string_view column) const;
  std::string text(std::string_view column) const;  // "" when absent

  // One JSON object on one line, without the newline.
  std::string json_line() const;
  // The inverse of json_line; throws std::runtime_error on anything else.
  static ResultRow from_json_line(const std::string& line);

 private:
  void put(ResultCell cell);  // replaces the cell of the same column, else appends

  std::vector<ResultCell> cells_;
};

}  // namespace aolab
