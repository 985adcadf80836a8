#include "bench/row_cells.hpp"

#include "pipeline/technique_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>

namespace aolab {
namespace {

// Linear between the closest ranks, so the 0.5 quantile is the median of pass_timings.hpp.
double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return NAN;
  std::sort(samples.begin(), samples.end());
  const double rank = q * static_cast<double>(samples.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, samples.size() - 1);
  return samples[below] + (rank - static_cast<double>(below)) * (samples[above] - samples[below]);
}

void add_spread(ResultRow& row, const std::string& prefix, const std::vector<double>& samples) {
  row.set(prefix + ".median", samples.empty() ? NAN : median(samples));
  row.set(prefix + ".p10", quantile(samples, 0.1));
  row.set(prefix + ".p90", quantile(samples, 0.9));
}

// "level 0" -> "level_0": column names stay one word per dot.
std::string column_word(std::string name) {
  std::replace_if(name.begin(), name.end(), [](char c) { return c == ' ' || c == '.' || c == ','; }, '_');
  return name;
}

bool is_number(const std::string& text) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

std::string join(const std::vector<std::string>& names, const char* separator) {
  std::string text;
  for (const std::string& name : names) {
    if (!text.empty()) text += separator;
    text += name;
  }
  return text;
}

}  // namespace

void add_identity_cells(ResultRow& row, const SweepIdentity& sweep, const Combination& combination,
                        const PipelineConfig& config, int frames, int warmup) {
  row.set("sweep", sweep.name);
  row.set("sweep_hash", sweep.hash);
  row.set("index", combination.index);
  row.set("key", combination.key);
  row.set("series", join(combination.series, "+"));
  row.set("technique", combination.technique);
  row.set("config", combination.config.string());
  row.set("scene", combination.scene);
  row.set("view", combination.view);
  row.set("width", combination.width);
  row.set("height", combination.height);
  row.set("params", params_text(combination));
  for (const SweepOverride& change : combination.params) {
    if (is_number(change.value)) row.set("param." + change.key, std::strtod(change.value.c_str(), nullptr));
    else row.set("param." + change.key, change.value);
  }
  row.set("frames", frames);
  row.set("warmup", warmup);
  const int pass = technique_pass(config);
  row.set("ao_pass", pass < 0 ? "" : config.passes[pass].name);
  const ParamValues* params = pass < 0 ? nullptr : technique_params(config.passes[pass]);
  row.set("samples", params && params->has("samples") ? params->number("samples") : NAN);
}

void add_timing_cells(ResultRow& row, const FrameTimings& timings) {
  row.set("clock", std::string(clock_name(timings.clock)));
  for (const PassTimings& pass : timings.passes) {
    add_spread(row, pass.name + ".primary_ms", pass.samples(timings.clock));
    add_spread(row, pass.name + ".wall_ms", pass.wall_ms);
    add_spread(row, pass.name + ".gl_ms", pass.gl_ms);
    for (const auto& [section, samples] : pass.sections_ms)
      row.set(pass.name + "." + column_word(section) + ".wall_ms.median", median(samples));
  }
  add_spread(row, "frame.wall_ms", timings.frame_ms);
  row.set("host_overhead_ms", timings.host_overhead_ms());
}

void add_machine_cells(ResultRow& row, const MachineInfo& machine, const std::string& renderer) {
  row.set("renderer", renderer);
  row.set("host", machine.host);
  row.set("cpu", machine.cpu);
  row.set("cores", machine.cores);
  row.set("git", machine.git);
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  row.set("time", text);
}

}  // namespace aolab
