#include "tune/tune_objective.hpp"

#include "pipeline/pass_timings.hpp"

#include <algorithm>
#include <stdexcept>

namespace aolab {
namespace {

// The median wall time of the named passes, summed.
double passes_ms(const FrameTimings& timings, std::span<const std::string> names) {
  double sum = 0;
  for (const PassTimings& pass : timings.passes)
    if (std::find(names.begin(), names.end(), pass.name) != names.end()) sum += median(pass.wall_ms);
  return sum;
}

}  // namespace

std::string_view metric_name(std::size_t metric) { return metrics()[metric].id; }

double metric_error(const ErrorStats& stats, std::size_t metric) {
  return *aolab::metric_error(metrics()[metric], stats[metric]);
}

TuneObjective::TuneObjective(const PluginRegistry& plugins, std::vector<ViewSpec> views,
                             const ReferenceSettings& reference, const std::filesystem::path& cache_dir,
                             const ReferenceProgress& progress) {
  for (ViewSpec& spec : views) {
    View& view = views_.emplace_back();
    names_.push_back(spec.name);
    view.run = std::make_unique<PipelineRun>(plugins, std::move(spec.config));
    view.run->render(1);
    view.reference = reference_for_run(*view.run, reference, cache_dir, progress);
    view.geometry = geometry_mask(view.reference.visibility);
  }
  for (const AoImage& image : ao_images(*views_.front().run)) ao_passes_.push_back(image.pass);
  if (ao_passes_.empty()) throw std::invalid_argument("the pipeline computes no AO image to tune");
}

Measurement TuneObjective::measure(const SearchSpace& space, std::span<const double> unit, int frames) {
  Measurement measurement;
  for (View& view : views_) {
    PipelineConfig changed = view.run->config();
    space.apply(unit, changed);
    for (const auto& [pass, base] : space.touched_passes()) {
      const PassConfig& edited = changed.passes[static_cast<std::size_t>(changed.pass_index(pass))];
      view.run->set_params(pass, base ? edited.base->params : edited.params, base);
    }
    view.run->render(frames, 1);
    const std::vector<AoImage> images = ao_images(*view.run);
    measurement.views.push_back(
        compare_ao(view.reference.visibility, images.back().visibility, view.geometry, &view.reference.depth).all);
    measurement.ao_ms += passes_ms(view.run->renderer().timings(), ao_passes_) / static_cast<double>(views_.size());
  }
  return measurement;
}

}  // namespace aolab
