#include "stability/stability_report.hpp"

#include "io/durable_file.hpp"
#include "io/json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace aolab {
namespace {

// Jitter and orbit as table rows: cases with one unnamed run.
std::vector<CaseOutcome> sequence_outcomes(const TechniqueStability& technique) {
  return {{"", flicker_numbers(technique.jitter.flicker), technique.jitter.worst},
          {"", flicker_numbers(technique.orbit.flicker), technique.orbit.worst}};
}

Json numbers_json(const Numbers& numbers) {
  Json json = Json::object();
  for (const auto& [name, value] : numbers) json[name] = value;
  return json;
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string csv_number(double value) {
  if (!std::isfinite(value)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

}  // namespace

void write_stability_json(const std::filesystem::path& file, const std::vector<TechniqueStability>& techniques) {
  Json json = {{"techniques", Json::array()}};
  for (const TechniqueStability& technique : techniques) {
    Json cases = Json::object();
    for (const CaseResult& measured : technique.cases) {
      Json& runs = cases[measured.name] = Json::object();
      for (const CaseOutcome& outcome : measured.runs) runs[outcome.run] = numbers_json(outcome.numbers);
    }
    json["techniques"].push_back({{"config", technique.config},
                                  {"plugin", technique.plugin},
                                  {"jitter", numbers_json(flicker_numbers(technique.jitter.flicker))},
                                  {"orbit", numbers_json(flicker_numbers(technique.orbit.flicker))},
                                  {"cases", cases}});
  }
  replace_durably(file, json_text(json));
}

void write_stability_csv(const std::filesystem::path& file, const std::vector<TechniqueStability>& techniques) {
  std::vector<std::string> columns;
  const auto add_columns = [&](const Numbers& numbers) {
    for (const auto& [name, value] : numbers)
      if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
  };
  std::string body;
  const auto add_row = [&](const TechniqueStability& technique, const std::string& case_name, const CaseOutcome& outcome) {
    body += csv_cell(technique.config) + "," + csv_cell(technique.plugin) + "," + case_name + "," + csv_cell(outcome.run);
    for (const std::string& column : columns) {
      const auto found = std::find_if(outcome.numbers.begin(), outcome.numbers.end(),
                                      [&](const auto& number) { return number.first == column; });
      body += ',';
      if (found != outcome.numbers.end()) body += csv_number(found->second);
    }
    body += "\n";
  };
  for (int pass = 0; pass < 2; ++pass)  // the columns first, then the rows that use them
    for (const TechniqueStability& technique : techniques) {
      const std::vector<CaseOutcome> sequences = sequence_outcomes(technique);
      const char* const names[] = {"jitter", "orbit"};
      for (std::size_t i = 0; i < sequences.size(); ++i)
        pass == 0 ? add_columns(sequences[i].numbers) : add_row(technique, names[i], sequences[i]);
      for (const CaseResult& measured : technique.cases)
        for (const CaseOutcome& outcome : measured.runs)
          pass == 0 ? add_columns(outcome.numbers) : add_row(technique, measured.name, outcome);
    }
  std::string header = "config,plugin,case,run";
  for (const std::string& column : columns) {
    header += ',';
    header += csv_cell(column);
  }
  replace_durably(file, header + "\n" + body);
}

void write_stability_images(const std::filesystem::path& folder, const TechniqueStability& technique) {
  const std::filesystem::path dir = folder / "images" / std::filesystem::path(technique.config).stem();
  std::filesystem::create_directories(dir);
  const auto write_pair = [&](const std::string& name, const FrameImages& images) {
    write_png(dir / (name + ".png"), images.ao);
    write_png(dir / (name + ".reference.png"), images.reference);
  };
  write_pair("jitter", technique.jitter.worst);
  write_pair("orbit", technique.orbit.worst);
  for (const CaseResult& measured : technique.cases)
    for (const CaseOutcome& outcome : measured.runs) write_pair(measured.name + "-" + outcome.run, outcome.images);
}

}  // namespace aolab
