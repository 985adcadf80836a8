#include "bench/sweep_file.hpp"

#include "io/config_error.hpp"
#include "io/config_node.hpp"
#include "io/config_values.hpp"
#include "io/did_you_mean.hpp"
#include "io/yaml_file.hpp"
#include "pipeline/pipeline_run.hpp"
#include "scene/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace aolab {
namespace {

constexpr NumberRange kFrames{1, kMaxFrames, ""};
constexpr NumberRange kWarmup{0, kMaxFrames, ""};
constexpr NumberRange kRays{1, kMaxReferenceRays, ""};
constexpr NumberRange kReferenceRadius{0.001, 1000, "m"};
constexpr NumberRange kLimitThickness{0.001, 1000, "m"};
constexpr NumberRange kLimitLayers{1, 2, ""};
constexpr NumberRange kStabilityFrames{2, 1000, ""};
constexpr int kMaxSize = 16384;
constexpr int kMaxRangeValues = 1000;
constexpr double kMaxSeriesCombinations = 10000;  // expanding and checking more would take minutes

// The value as a --set would spell it, so equal values give equal combination keys: numbers in
// their shortest form ("1" for 1.0), lists and maps in flow style.
std::string canonical_value(const YAML::Node& node) {
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    char* end = nullptr;
    const double number = std::strtod(text.c_str(), &end);
    const bool numeric = !text.empty() && end == text.c_str() + text.size() && std::isfinite(number);
    return numeric ? format_number(number) : text;
  }
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

SweepOverride make_override(const std::string& key, const ConfigNode& value) {
  if (!value.yaml().IsDefined() || value.yaml().IsNull()) value.fail(value.key() + " needs a value");
  return {key, canonical_value(value.yaml()), value.location()};
}

std::vector<SweepOverride> read_set(const ConfigNode& node) {
  std::vector<SweepOverride> set;
  for (const ConfigNode::Entry& entry : node.entries()) set.push_back(make_override(entry.name, entry.value));
  return set;
}

SweepTechnique read_technique(const ConfigNode::Entry& entry, const std::filesystem::path& folder) {
  SweepTechnique technique{entry.name, {}, {}, entry.name_location};
  const ConfigNode& node = entry.value;
  std::optional<ConfigNode> config = node.yaml().IsScalar() ? node : std::optional<ConfigNode>();
  if (!config) {
    node.expect_keys({"config", "set"});
    config = node.at("config");
    if (std::optional<ConfigNode> set = node.find("set")) technique.set = read_set(*set);
  }
  technique.config = (folder / read_name(*config)).lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(technique.config, error))
    config->fail(config->key() + ": no config file " + technique.config.string());
  return technique;
}

SweepSize read_size(const ConfigNode& node) {
  const std::string text = read_name(node);
  int width = 0, height = 0, used = 0;
  const bool parsed = std::sscanf(text.c_str(), "%dx%d%n", &width, &height, &used) == 2 &&
                      used == static_cast<int>(text.size());
  if (!parsed || width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    node.fail(node.key() + " must be WIDTHxHEIGHT with each from 1 to " + std::to_string(kMaxSize) +
              " (e.g. 1920x1080), got " + node.describe());
  return {width, height, node.location()};
}

// A scene file is relative to the sweep file's folder, as a config's scene is to the config's.
SweepScene read_scene(const ConfigNode::Entry& entry, const std::filesystem::path& folder) {
  const bool file = scene_file_kind(entry.name).has_value();
  SweepScene scene{file ? (folder / entry.name).lexically_normal().string() : entry.name, entry.name_location, {}, {}};
  if (entry.value.yaml().IsNull()) return scene;
  for (const ConfigNode& view : entry.value.elements()) {
    scene.views.push_back(read_name(view));
    scene.view_locations.push_back(view.location());
  }
  return scene;
}

// {from, to, step}: from, from + step, ... up to `to` included.
std::vector<SweepOverride> read_range(const std::string& key, const ConfigNode& node) {
  node.expect_keys({"from", "to", "step"});
  const double from = read_number(node.at("from"));
  const double to = read_number(node.at("to"));
  const ConfigNode step_node = node.at("step");
  const double step = read_number(step_node);
  if (step <= 0) step_node.fail(step_node.key() + " must be greater than 0");
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count < 1 || count > kMaxRangeValues)
    node.fail(node.key() + " gives " + format_number(std::max(count, 0.0)) + " values; a range gives 1 to " +
              std::to_string(kMaxRangeValues));
  std::vector<SweepOverride> values;
  for (int i = 0; i < static_cast<int>(count); ++i) {
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", from + i * step);  // 0.1 * 3 is 0.3, not 0.30000000000000004
    values.push_back({key, format_number(std::strtod(text, nullptr)), node.location()});
  }
  return values;
}

SweepAxis read_axis(const ConfigNode::Entry& entry) {
  SweepAxis axis{entry.name, {}};
  const ConfigNode& node = entry.value;
  if (node.yaml().IsMap()) axis.values = read_range(entry.name, node);
  else if (node.yaml().IsSequence())
    for (const ConfigNode& value : node.elements()) axis.values.push_back(make_override(entry.name, value));
  else axis.values.push_back(make_override(entry.name, node));
  if (axis.values.empty()) node.fail(node.key() + " must list at least one value");
  return axis;
}

std::vector<std::string> technique_names(const Sweep& sweep) {
  std::vector<std::string> names;
  for (const SweepTechnique& technique : sweep.techniques) names.push_back(technique.name);
  return names;
}

void read_series_techniques(const std::optional<ConfigNode>& node, const Sweep& sweep, SweepSeries& series) {
  const std::vector<std::string> all = technique_names(sweep);
  if (!node) {
    series.techniques = all;
    return;
  }
  const std::vector<std::string_view> known(all.begin(), all.end());
  for (const ConfigNode& element : node->elements()) {
    const std::string name = read_name(element);
    if (!sweep.technique(name))
      element.fail("unknown technique '" + name + "'" + did_you_mean(name, known) + "; the sweep's techniques are " +
                   list_names(known));
    series.techniques.push_back(name);
    series.technique_locations.push_back(element.location());
  }
}

std::string count_text(double count) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", count);
  return text;
}

// Checked before the series is expanded: two ranges of 1000 values would make a million pipelines.
void check_series_size(const ConfigNode& node, const SweepSeries& series) {
  double views = 0;
  for (const SweepScene& scene : series.scenes) views += std::max<std::size_t>(scene.views.size(), 1);
  double grid_points = 1;
  for (const SweepAxis& axis : series.grid) grid_points *= static_cast<double>(axis.values.size());
  const double combinations =
      static_cast<double>(series.techniques.size()) * views * static_cast<double>(series.sizes.size()) * grid_points;
  if (combinations > kMaxSeriesCombinations)
    (series.grid.empty() ? node : node.at("grid"))
        .fail("series '" + series.name + "' has " + count_text(combinations) + " combinations (" +
              std::to_string(series.techniques.size()) + " techniques x " + count_text(views) + " scene views x " +
              std::to_string(series.sizes.size()) + " sizes x " + count_text(grid_points) +
              " grid points); a series may have at most " + count_text(kMaxSeriesCombinations));
}

SweepSeries read_series(const ConfigNode& node, const Sweep& sweep) {
  const std::filesystem::path folder = sweep.file.parent_path();
  node.expect_keys({"name", "techniques", "scenes", "sizes", "set", "grid"});
  SweepSeries series;
  series.name = read_name(node.at("name"));
  read_series_techniques(node.find("techniques"), sweep, series);
  for (const ConfigNode::Entry& entry : node.at("scenes").entries()) series.scenes.push_back(read_scene(entry, folder));
  for (const ConfigNode& size : node.at("sizes").elements()) series.sizes.push_back(read_size(size));
  if (std::optional<ConfigNode> set = node.find("set")) series.set = read_set(*set);
  if (std::optional<ConfigNode> grid = node.find("grid"))
    for (const ConfigNode::Entry& entry : grid->entries()) series.grid.push_back(read_axis(entry));
  if (series.scenes.empty()) node.at("scenes").fail(series.name + ": scenes must name at least one scene");
  if (series.sizes.empty()) node.at("sizes").fail(series.name + ": sizes must list at least one size");
  check_series_size(node, series);
  return series;
}

void read_reference(const ConfigNode& node, ReferenceSpec& reference) {
  node.expect_keys({"rays", "falloff", "limit", "limit_thickness", "limit_layers", "radius"});
  if (std::optional<ConfigNode> radius = node.find("radius")) reference.radius = read_number(*radius, kReferenceRadius);
  if (std::optional<ConfigNode> limit = node.find("limit")) reference.screen_space_limit = read_bool(*limit);
  if (std::optional<ConfigNode> thickness = node.find("limit_thickness")) {
    if (!reference.screen_space_limit) thickness->fail("limit_thickness sets up the screen-space limit: add limit: true");
    reference.limit_thickness = static_cast<float>(read_number(*thickness, kLimitThickness));
  }
  if (std::optional<ConfigNode> layers = node.find("limit_layers")) {
    if (!reference.screen_space_limit) layers->fail("limit_layers sets up the screen-space limit: add limit: true");
    reference.limit_layers = static_cast<int>(read_integer(*layers, kLimitLayers));
    if (reference.limit_layers == 2 && std::isinf(reference.limit_thickness))
      layers->fail("limit_layers 2 needs a finite limit_thickness (with an infinite one two layers are one)");
  }
  if (std::optional<ConfigNode> rays = node.find("rays")) reference.rays = static_cast<int>(read_integer(*rays, kRays));
  if (std::optional<ConfigNode> falloff = node.find("falloff")) try {
      reference.falloff = parse_falloff(read_name(*falloff));
    } catch (const std::invalid_argument& error) {
      falloff->fail(falloff->key() + ": " + error.what());
    }
}

// `stability: [jitter, orbit]`, or `stability: {measures: [jitter], frames: 8}`.
void read_stability(const ConfigNode& node, StabilitySpec& stability) {
  if (node.yaml().IsMap()) {
    node.expect_keys({"measures", "frames"});
    if (std::optional<ConfigNode> frames = node.find("frames"))
      stability.frames = static_cast<int>(read_integer(*frames, kStabilityFrames));
  }
  const ConfigNode measures = node.yaml().IsMap() ? node.at("measures") : node;
  const std::vector<std::string_view> known{"jitter", "orbit"};
  for (const ConfigNode& element : measures.elements()) {
    const std::string name = read_name(element);
    if (std::find(known.begin(), known.end(), name) == known.end())
      element.fail("unknown stability measure '" + name + "'" + did_you_mean(name, known) + "; the measures are " +
                   list_names(known));
    stability.measures.push_back(name);
  }
}

}  // namespace

Sweep load_sweep(const std::filesystem::path& file) {
  const SourceMap sources(file);
  const ConfigNode root(read_yaml_file(file, sources), sources);
  if (root.find("passes") && !root.find("series"))
    root.fail("this is a pipeline (it has 'passes:'), not a sweep file: render it with `aolab run " + file.string() +
              "`, or name it under a sweep's 'techniques:'");
  root.expect_keys({"name", "frames", "warmup", "reference", "stability", "techniques", "series"});
  Sweep sweep;
  sweep.file = file;
  std::optional<ConfigNode> name = root.find("name");
  sweep.name = name ? read_name(*name) : file.stem().string();
  if (std::optional<ConfigNode> frames = root.find("frames")) sweep.frames = static_cast<int>(read_integer(*frames, kFrames));
  if (std::optional<ConfigNode> warmup = root.find("warmup")) sweep.warmup = static_cast<int>(read_integer(*warmup, kWarmup));
  if (std::optional<ConfigNode> reference = root.find("reference")) read_reference(*reference, sweep.reference);
  if (std::optional<ConfigNode> stability = root.find("stability")) read_stability(*stability, sweep.stability);
  for (const ConfigNode::Entry& entry : root.at("techniques").entries())
    sweep.techniques.push_back(read_technique(entry, file.parent_path()));
  for (const ConfigNode& node : root.at("series").elements()) {
    SweepSeries series = read_series(node, sweep);
    for (const SweepSeries& earlier : sweep.series)
      if (earlier.name == series.name) node.at("name").fail("duplicate series name '" + series.name + "'");
    sweep.series.push_back(std::move(series));
  }
  if (sweep.techniques.empty()) root.at("techniques").fail("techniques must name at least one technique");
  if (sweep.series.empty()) root.at("series").fail("series must list at least one series");
  return sweep;
}

}  // namespace aolab
