#include "bench/combination.hpp"

#include <algorithm>
#include <map>

namespace aolab {
namespace {

// The last value each key gets, in key order.
std::vector<SweepOverride> last_values(const std::vector<SweepOverride>& overrides) {
  std::map<std::string, SweepOverride> last;
  for (const SweepOverride& change : overrides) last.insert_or_assign(change.key, change);
  std::vector<SweepOverride> result;
  for (auto& [key, change] : last) result.push_back(std::move(change));
  return result;
}

struct Cell {  // one scene, view and size of a series
  const SweepScene* scene;
  std::size_t view;  // index into scene->views; ignored when it has none
  const SweepSize* size;
};

Combination make_combination(const SweepSeries& series, const SweepTechnique& technique, const Cell& cell,
                             const std::vector<SweepOverride>& grid_values) {
  Combination c;
  c.technique = technique.name;
  c.config = technique.config;
  c.scene = cell.scene->scene;
  c.width = cell.size->width;
  c.height = cell.size->height;
  c.series = {series.name};
  std::vector<SweepOverride> params = series.set;
  params.insert(params.end(), grid_values.begin(), grid_values.end());
  c.params = last_values(params);
  c.overrides = technique.set;
  c.overrides.push_back({"output.width", std::to_string(c.width), cell.size->location});
  c.overrides.push_back({"output.height", std::to_string(c.height), cell.size->location});
  c.overrides.push_back({"scene", c.scene, cell.scene->location});
  if (!cell.scene->views.empty()) {
    c.view = cell.scene->views[cell.view];
    c.overrides.push_back({"camera", "{view: " + c.view + "}", cell.scene->view_locations[cell.view]});
  }
  c.overrides.insert(c.overrides.end(), params.begin(), params.end());
  c.key = c.technique + "|" + c.scene + "|" + c.view + "|" + std::to_string(c.width) + "x" +
          std::to_string(c.height) + "|" + params_text(c);
  return c;
}

// Calls `visit` with one value per axis for every point of the grid, the first axis slowest.
template <class Visit>
void for_each_grid_point(const std::vector<SweepAxis>& grid, std::vector<SweepOverride>& point, Visit&& visit) {
  if (point.size() == grid.size()) {
    visit(point);
    return;
  }
  for (const SweepOverride& value : grid[point.size()].values) {
    point.push_back(value);
    for_each_grid_point(grid, point, visit);
    point.pop_back();
  }
}

std::vector<Cell> cells(const SweepSeries& series) {
  std::vector<Cell> result;
  for (const SweepScene& scene : series.scenes)
    for (std::size_t view = 0; view < std::max<std::size_t>(scene.views.size(), 1); ++view)
      for (const SweepSize& size : series.sizes) result.push_back({&scene, view, &size});
  return result;
}

void add(std::vector<Combination>& all, Combination combination) {
  for (Combination& earlier : all)
    if (earlier.key == combination.key) {
      earlier.series.push_back(combination.series.front());
      return;
    }
  combination.index = static_cast<int>(all.size());
  all.push_back(std::move(combination));
}

void mark_image_sets(std::vector<Combination>& all) {
  std::vector<std::string> seen;
  for (Combination& c : all) {
    const std::string set = c.technique + "|" + image_set_name(c);
    c.saves_images = std::find(seen.begin(), seen.end(), set) == seen.end();
    if (c.saves_images) seen.push_back(set);
  }
}

}  // namespace

std::vector<Combination> expand_sweep(const Sweep& sweep) {
  std::vector<Combination> all;
  for (const SweepSeries& series : sweep.series)
    for (const std::string& name : series.techniques)
      for (const Cell& cell : cells(series)) {
        std::vector<SweepOverride> point;
        for_each_grid_point(series.grid, point, [&](const std::vector<SweepOverride>& values) {
          add(all, make_combination(series, *sweep.technique(name), cell, values));
        });
      }
  mark_image_sets(all);
  return all;
}

std::string params_text(const Combination& combination) {
  std::string text;
  for (const SweepOverride& change : combination.params) {
    if (!text.empty()) text += ',';
    text += change.text();
  }
  return text;
}

std::string image_set_name(const Combination& combination) {
  return std::filesystem::path(combination.scene).stem().string() + "-" +
         (combination.view.empty() ? "camera" : combination.view) + "-" + std::to_string(combination.width) + "x" +
         std::to_string(combination.height);
}

}  // namespace aolab
