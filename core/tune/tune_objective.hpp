// What one candidate of `aolab tune` scores: its final AO against the ray-traced reference on every
// view (the reference traced once per view at the chosen radius, cached), and the time of the
// passes that compute AO (the technique and its blur), median of a few frames.
#pragma once

#include "metrics/error_metrics.hpp"
#include "pipeline/pipeline_run.hpp"
#include "reference/run_reference.hpp"
#include "tune/search_space.hpp"

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {

std::string_view metric_name(std::size_t metric);
// The metric of `stats` as an error to minimise.
double metric_error(const ErrorStats& stats, std::size_t metric);

struct ViewSpec {
  std::string name;  // "forge/front"
  PipelineConfig config;
};

struct Measurement {
  std::vector<ErrorStats> views;  // in the order of the views
  double ao_ms = 0;               // the AO passes' median wall time, averaged over the views
};

class TuneObjective {
 public:
  // Builds a run per view on the current GL context and finds (or traces) each view's reference.
  TuneObjective(const PluginRegistry& plugins, std::vector<ViewSpec> views, const ReferenceSettings& reference,
                const std::filesystem::path& cache_dir, const ReferenceProgress& progress);

  // The views' configs with the unit point applied, rendered `frames` times after one warm-up frame.
  Measurement measure(const SearchSpace& space, std::span<const double> unit, int frames);

  const std::vector<std::string>& view_names() const { return names_; }
  const std::vector<std::string>& ao_passes() const { return ao_passes_; }  // timed, in pass order
  std::string final_ao_pass() const { return ao_passes_.back(); }

 private:
  struct View {
    std::unique_ptr<PipelineRun> run;
    RunReference reference;
    Image geometry;
  };
  std::vector<std::string> names_;
  std::vector<View> views_;
  std::vector<std::string> ao_passes_;
};

}  // namespace aolab
