// A benchmark sweep as its YAML file describes it: techniques (a pipeline config each), and series
// of measurements, each the product of scenes x views, sizes and a parameter grid.
#pragma once

#include "io/source_location.hpp"
#include "reference/reference_ao.hpp"

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace aolab {

// One `--set`-style change to a technique's config, with the place in the sweep file it comes
// from, so that load_pipeline's complaints about it can point there.
struct SweepOverride {
  std::string key;    // "ao.radius", "output.width", "camera"
  std::string value;  // YAML text, canonical: "1" for 1.0, "[1,0.5]"
  SourceLocation location;

  std::string text() const { return key + "=" + value; }
};

struct SweepTechnique {
  std::string name;
  std::filesystem::path config;        // resolved against the sweep file's folder
  std::vector<SweepOverride> set;      // always applied to this technique
  SourceLocation location;
};

struct SweepSize {
  int width = 0;
  int height = 0;
  SourceLocation location;
};

struct SweepScene {
  std::string scene;
  SourceLocation location;
  std::vector<std::string> views;              // empty: the config's own camera
  std::vector<SourceLocation> view_locations;  // one per view
};

// One grid axis: a key and the values it takes.
struct SweepAxis {
  std::string key;
  std::vector<SweepOverride> values;
};

struct SweepSeries {
  std::string name;
  std::vector<std::string> techniques;  // names from Sweep::techniques
  std::vector<SourceLocation> technique_locations;
  std::vector<SweepScene> scenes;
  std::vector<SweepSize> sizes;
  std::vector<SweepOverride> set;  // applied to every combination of the series
  std::vector<SweepAxis> grid;     // every combination of values, the first axis slowest
};

struct ReferenceSpec {
  int rays = 256;
  Falloff falloff = Falloff::None;
  bool screen_space_limit = false;  // also the error against the limit: minutes per view at 720p
  float limit_thickness = std::numeric_limits<float>::infinity();  // the limit's --thickness
  int limit_layers = 1;                                            // the limit's --layers
  std::optional<double> radius;     // every row against this one radius, not its technique's own
};

// The stability measures a sweep asks for of every combination ("jitter", "orbit"), over
// `frames` frames each, as `aolab stability` makes them.
struct StabilitySpec {
  std::vector<std::string> measures;
  int frames = 16;
};

struct Sweep {
  std::filesystem::path file;
  std::string name;
  int frames = 10;
  int warmup = 3;
  ReferenceSpec reference;
  StabilitySpec stability;
  std::vector<SweepTechnique> techniques;
  std::vector<SweepSeries> series;

  const SweepTechnique* technique(const std::string& name) const {
    for (const SweepTechnique& t : techniques)
      if (t.name == name) return &t;
    return nullptr;
  }
};

}  // namespace aolab
