#include "metrics/error_stats.hpp"

namespace aolab {
namespace {

ErrorSamples gather(const Image& reference, const Image& estimate, const std::vector<double>& ssim_map, const Image& mask) {
  ErrorSamples samples;
  for (std::size_t i = 0; i < mask.pixels.size(); ++i) {
    if (mask.pixels[i] == 0) continue;
    samples.reference.push_back(reference.pixels[i]);
    samples.estimate.push_back(usable_estimate(reference.pixels[i], estimate.pixels[i]));
    samples.ssim.push_back(ssim_map[i]);
    if (!std::isfinite(estimate.pixels[i])) ++samples.nonfinite;
  }
  return samples;
}

}  // namespace

ErrorStats::ErrorStats() {
  for (const Metric& metric : metrics()) values.push_back(metric.empty);
}

ErrorStats error_stats(const Image& reference, const Image& estimate, const std::vector<double>& ssim_map,
                       const Image& mask) {
  const ErrorSamples samples = gather(reference, estimate, ssim_map, mask);
  ErrorStats stats;
  stats.pixels = samples.reference.size();
  if (stats.pixels == 0) return stats;
  for (std::size_t i = 0; i < metrics().size(); ++i) stats.values[i] = metrics()[i].compute(samples);
  return stats;
}

}  // namespace aolab
