#include "bench/result_row.hpp"

#include "io/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace aolab {

void ResultRow::put(ResultCell cell) {
  for (ResultCell& existing : cells_)
    if (existing.column == cell.column) {
      existing = std::move(cell);
      return;
    }
  cells_.push_back(std::move(cell));
}

void ResultRow::set(std::string column, std::string text) { put({std::move(column), std::move(text), false}); }

void ResultRow::set(std::string column, double value) {
  char text[32] = "";
  if (std::isfinite(value)) std::snprintf(text, sizeof text, "%.9g", value);
  put({std::move(column), text, true});
}

const ResultCell* ResultRow::find(std::string_view column) const {
  for (const ResultCell& cell : cells_)
    if (cell.column == column) return &cell;
  return nullptr;
}

std::string ResultRow::text(std::string_view column) const {
  const ResultCell* cell = find(column);
  return cell ? cell->text : std::string();
}

std::string ResultRow::json_line() const {
  Json json = Json::object();
  for (const ResultCell& cell : cells_)
    json[cell.column] = !cell.number ? Json(cell.text) : cell.text.empty() ? Json(nullptr) : Json(std::strtod(cell.text.c_str(), nullptr));
  return aolab::json_line(json);
}

ResultRow ResultRow::from_json_line(const std::string& line) {
  const Json json = parse_json(line);
  if (!json.is_object()) throw std::runtime_error("not a JSON object");
  ResultRow row;
  for (const auto& [column, value] : json.items()) {
    if (value.is_null()) row.put({column, "", true});
    else if (value.is_string()) row.put({column, value.get<std::string>(), false});
    else if (value.is_number()) row.set(column, value.get<double>());
    else throw std::runtime_error("field '" + column + "' is not a string or a number");
  }
  return row;
}

}  // namespace aolab
