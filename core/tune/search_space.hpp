// What `aolab tune` may change: the declared parameters of the AO pass, of its base (a wrapper's)
// and of any other pass named as PASS.ID, each mapped to [0, 1] so that one search handles them all.
#pragma once

#include "pipeline/pipeline_config.hpp"

#include <span>
#include <string>
#include <vector>

namespace aolab {

struct TuneParameter {
  std::string name;  // "radius" (the AO pass's), "base.radius", "blur.radius"; "weights.2" for a list element
  std::string pass;  // the pass that declares it
  bool base = false;       // a parameter of that pass's base technique
  int index = 0;           // into the plugin's declared parameters
  int element = 0;         // FloatList only: which element
  ParamType type = ParamType::Float;
  double min = 0;
  double max = 1;
  bool log_scale = false;  // ranges from a positive minimum over more than a decade
  std::vector<std::string> choices;  // Enum: the declared names; Bool: false, true
  double default_value = 0;          // the declared default (a list's element, or its last)

  // A unit coordinate's value: integers rounded, enums and flags as choice indices.
  double value_at(double unit) const;
  double unit_of(double value) const;  // the inverse, clamped to [0, 1]
};

class SearchSpace {
 public:
  // The AO pass's parameters and its base's but those of role cost and the untunable ones, or
  // those `requested` names ("radius", "base.samples", "blur.radius"); throws ConfigError at
  // `option` for a name no pass declares, with a did-you-mean, and for an untunable one.
  // FloatList parameters give one coordinate per element of their value.
  SearchSpace(const PipelineConfig& config, std::span<const std::string> requested, const std::string& option);

  const std::vector<TuneParameter>& parameters() const { return parameters_; }
  std::size_t size() const { return parameters_.size(); }

  std::vector<double> unit_point(const PipelineConfig& config) const;  // the config's own values
  std::vector<double> default_point() const;                           // the declared defaults
  void apply(std::span<const double> unit, PipelineConfig& config) const;
  // "radius=1.25 samples=9": the values a unit point gives, as a key and for people.
  std::string describe(std::span<const double> unit) const;
  // The passes apply() changes: (pass name, base) pairs, each once.
  std::vector<std::pair<std::string, bool>> touched_passes() const;

 private:
  std::vector<TuneParameter> parameters_;
};

}  // namespace aolab
