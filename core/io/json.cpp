#include "io/json.hpp"

#include "io/output_path.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace aolab {
namespace {

double nine_digits(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return std::strtod(text, nullptr);
}

// nlohmann writes a double by its shortest round trip; rounding first keeps float data at the
// digits it has instead of the 17 of its widened double.
void round_for_writing(Json& json) {
  if (json.is_structured()) {
    for (auto& item : json.items()) round_for_writing(item.value());
    return;
  }
  if (!json.is_number_float()) return;
  const double value = json.get<double>();
  if (!std::isfinite(value)) json = nullptr;
  else if (value == std::trunc(value) && std::abs(value) < 1e15) json = static_cast<std::int64_t>(value);
  else json = nine_digits(value);
}

Json for_writing(Json json) {
  round_for_writing(json);
  return json;
}

}  // namespace

Json json_numbers(const float* values, int count) {
  Json array = Json::array();
  for (int i = 0; i < count; ++i) array.push_back(static_cast<double>(values[i]));
  return array;
}

std::string json_text(const Json& json) { return for_writing(json).dump(2) + "\n"; }

std::string json_line(const Json& json) { return for_writing(json).dump(); }

void write_json_file(const std::filesystem::path& file, const Json& json) { write_whole_file(file, json_text(json)); }

Json parse_json(const std::string& text) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& error) {
    throw std::runtime_error(std::string("not JSON: ") + error.what());
  }
}

Json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  try {
    return parse_json(text);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(file.string() + ": " + error.what());
  }
}

}  // namespace aolab
