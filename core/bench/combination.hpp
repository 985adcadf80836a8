// The sweep expanded: one Combination per pipeline to render, in a fixed order, each with a key
// that names it across runs, resumes and shards.
#pragma once

#include "bench/sweep.hpp"

#include <string>
#include <vector>

namespace aolab {

struct Combination {
  int index = 0;        // position in the whole sweep; shards split on it
  std::string key;      // "alchemy|forge|front|1920x1080|ao.radius=1,ao.samples=16"
  std::string technique;
  std::filesystem::path config;
  std::string scene;
  std::string view;     // empty: the config's camera
  int width = 0;
  int height = 0;
  std::vector<SweepOverride> params;  // the series' and grid's overrides: the last value of each key, by key
  std::vector<std::string> series;      // every series that asked for it
  std::vector<SweepOverride> overrides;  // for load_pipeline, in the order they apply
  bool saves_images = false;  // the first of its technique, scene, view and size
};

// Every combination of every series: techniques, then scenes and views, then sizes, then the
// grid. A combination that two series both ask for is rendered once.
std::vector<Combination> expand_sweep(const Sweep& sweep);

// "ao.radius=1,ao.samples=16"; "" for a technique's own defaults.
std::string params_text(const Combination& combination);

// "forge-front-1920x1080": the folder of a combination's images.
std::string image_set_name(const Combination& combination);

}  // namespace aolab
