#include "bench/result_row.hpp"

#include "pipeline/json_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace aolab {
namespace {

// JsonWriter puts each field on a line of its own; a line break in its output is always layout,
// since it escapes those inside strings, so dropping them and the indent after them joins the lines.
std::string one_line(const std::string& text) {
  std::string line;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n') {
      line += text[i];
      continue;
    }
    while (i + 1 < text.size() && text[i + 1] == ' ') ++i;
  }
  return line;
}

}  // namespace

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
  std::ostringstream out;
  JsonWriter json(out);
  json.begin_object();
  for (const ResultCell& cell : cells_) {
    json.key(cell.column);
    if (cell.number) json.value(cell.text.empty() ? NAN : std::strtod(cell.text.c_str(), nullptr));
    else json.value(cell.text);
  }
  json.end_object();
  return one_line(out.str());
}

ResultRow ResultRow::from_json_line(const std::string& line) {
  YAML::Node node;
  try {
    node = YAML::Load(line);
  } catch (const YAML::Exception& error) {
    throw std::runtime_error("not a JSON object: " + error.msg);
  }
  if (!node.IsMap()) throw std::runtime_error("not a JSON object");
  ResultRow row;
  for (const auto& pair : node) {
    const YAML::Node& value = pair.second;
    if (value.IsNull()) row.put({pair.first.Scalar(), "", true});
    else if (value.IsScalar()) row.put({pair.first.Scalar(), value.Scalar(), value.Tag() != "!"});
    else throw std::runtime_error("field '" + pair.first.Scalar() + "' is not a string or a number");
  }
  return row;
}

}  // namespace aolab
