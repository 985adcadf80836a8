#include "tune/recommendation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <tuple>

namespace aolab {
namespace {

double number(const ResultRow& row, const std::string& column) {
  const ResultCell* cell = row.find(column);
  return cell && cell->number && !cell->text.empty() ? std::stod(cell->text) : NAN;
}

// A tune's rows carry the AO passes' time; a bench's, each pass's median.
double ao_ms(const ResultRow& row) {
  if (row.find("ao_ms")) return number(row, "ao_ms");
  const std::string ao = row.text("ao_pass"), final_ao = row.text("final_ao");
  const double blur = final_ao == ao ? 0 : number(row, final_ao + ".wall_ms.median");
  return number(row, ao + ".wall_ms.median") + blur;
}

void read_rows(const std::filesystem::path& file, std::vector<ResultRow>& rows) {
  std::ifstream in(file);
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    try {
      rows.push_back(ResultRow::from_json_line(line));
    } catch (const std::runtime_error& error) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line_number) + ": " + error.what());
    }
  }
}

}  // namespace

std::vector<ResultRow> read_result_rows(const std::filesystem::path& folder) {
  std::vector<ResultRow> rows;
  for (const char* name : {"results.jsonl", "evaluations.jsonl"})
    if (std::filesystem::exists(folder / name)) read_rows(folder / name, rows);
  if (rows.empty())
    throw std::runtime_error(folder.string() + ": no results.jsonl or evaluations.jsonl rows: give a folder that "
                             "aolab bench or aolab tune wrote");
  return rows;
}

std::vector<MeasuredSetting> measured_settings(const std::vector<ResultRow>& rows, const RecommendQuery& query) {
  double largest = 0;
  for (const ResultRow& row : rows) largest = std::max(largest, number(row, "width") * number(row, "height"));
  using Key = std::tuple<std::string, std::string, double>;
  std::map<Key, MeasuredSetting> settings;
  for (const ResultRow& row : rows) {
    const double value = number(row, "err." + row.text("final_ao") + "." + metrics()[query.metric].id);
    const double ms = ao_ms(row), radius = number(row, "radius");
    if (!std::isfinite(value) || !std::isfinite(ms) || number(row, "width") * number(row, "height") != largest) continue;
    if (query.radius && std::abs(radius - *query.radius) > 1e-6 * *query.radius) continue;
    MeasuredSetting& setting = settings[{row.text("technique"), row.text("params"), radius}];
    setting.technique = row.text("technique");
    setting.params = row.text("params");
    setting.width = static_cast<int>(number(row, "width"));
    setting.height = static_cast<int>(number(row, "height"));
    setting.radius = radius;
    setting.value += value;
    setting.ms += ms;
    ++setting.views;
  }
  std::vector<MeasuredSetting> averaged;
  for (auto& [key, setting] : settings) {
    setting.value /= setting.views;
    setting.ms /= setting.views;
    setting.error = metric_error(metrics()[query.metric], setting.value).value();
    averaged.push_back(setting);
  }
  return averaged;
}

std::optional<MeasuredSetting> recommend(const std::vector<MeasuredSetting>& settings, double budget_ms) {
  std::optional<MeasuredSetting> best;
  for (const MeasuredSetting& setting : settings)
    if (setting.ms <= budget_ms && (!best || setting.error < best->error)) best = setting;
  return best;
}

}  // namespace aolab

namespace aolab {

const MeasuredSetting& cheapest(const std::vector<MeasuredSetting>& settings) {
  return *std::min_element(settings.begin(), settings.end(),
                           [](const MeasuredSetting& a, const MeasuredSetting& b) { return a.ms < b.ms; });
}

std::string describe_setting(const MeasuredSetting& setting, std::size_t metric) {
  char text[160];
  std::snprintf(text, sizeof text, "%s %.4f in %.2f ms at %dx%d, r %g m", metrics()[metric].id.c_str(), setting.value,
                setting.ms, setting.width, setting.height, setting.radius);
  return setting.technique + (setting.params.empty() ? "" : " (" + setting.params + ")") + ", " + text;
}

std::vector<double> budget_steps(const std::vector<MeasuredSetting>& settings) {
  double dearest = 0;
  for (const MeasuredSetting& setting : settings) dearest = std::max(dearest, setting.ms);
  std::vector<double> budgets;
  for (double decade = std::pow(10.0, std::floor(std::log10(cheapest(settings).ms))); decade <= 2 * dearest; decade *= 10)
    for (double step : {1.0, 2.0, 5.0})
      if (step * decade >= cheapest(settings).ms && step * decade <= 2 * dearest) budgets.push_back(step * decade);
  return budgets;
}

}  // namespace aolab
