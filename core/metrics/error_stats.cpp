#include "metrics/error_stats.hpp"

#include <algorithm>
#include <numeric>

namespace aolab {

namespace {

struct Samples {
  std::vector<double> reference;
  std::vector<double> estimate;
  double ssim_sum = 0;
  std::size_t nonfinite = 0;
};

Samples gather(const Image& reference, const Image& estimate, const std::vector<double>& ssim_map, const Image& mask) {
  Samples samples;
  for (std::size_t i = 0; i < mask.pixels.size(); ++i) {
    if (mask.pixels[i] == 0) continue;
    samples.reference.push_back(reference.pixels[i]);
    samples.estimate.push_back(usable_estimate(reference.pixels[i], estimate.pixels[i]));
    samples.ssim_sum += ssim_map[i];
    if (!std::isfinite(estimate.pixels[i])) ++samples.nonfinite;
  }
  return samples;
}

double mean(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

// Nearest rank: the smallest error that at least 99 % of the pixels do not exceed.
double percentile_99(std::vector<double> errors) {
  const std::size_t rank = (99 * errors.size() + 99) / 100;
  std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(rank - 1), errors.end());
  return errors[rank - 1];
}

void add_errors(ErrorStats& stats, const Samples& samples) {
  std::vector<double> errors(samples.reference.size());
  double squares = 0, absolutes = 0, signed_sum = 0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    const double error = samples.estimate[i] - samples.reference[i];
    squares += error * error;
    absolutes += std::abs(error);
    signed_sum += error;
    errors[i] = std::abs(error);
  }
  const double n = static_cast<double>(errors.size());
  stats.rmse = std::sqrt(squares / n);
  stats.mae = absolutes / n;
  stats.bias = signed_sum / n;
  stats.p99_abs = percentile_99(std::move(errors));
}

// Least squares reference ~ gain * estimate + offset; a constant estimate explains nothing, so it
// gets gain 0 and the reference's mean.
void add_fit(ErrorStats& stats, const Samples& samples) {
  const auto [lowest, highest] = std::minmax_element(samples.estimate.begin(), samples.estimate.end());
  const double mean_estimate = mean(samples.estimate);
  const double mean_reference = mean(samples.reference);
  double covariance = 0, variance = 0;
  for (std::size_t i = 0; i < samples.estimate.size(); ++i) {
    covariance += (samples.estimate[i] - mean_estimate) * (samples.reference[i] - mean_reference);
    variance += (samples.estimate[i] - mean_estimate) * (samples.estimate[i] - mean_estimate);
  }
  stats.fit_gain = *lowest == *highest ? 0.0 : covariance / variance;
  stats.fit_offset = mean_reference - stats.fit_gain * mean_estimate;
  double squares = 0;
  for (std::size_t i = 0; i < samples.estimate.size(); ++i) {
    const double error = stats.fit_gain * samples.estimate[i] + stats.fit_offset - samples.reference[i];
    squares += error * error;
  }
  stats.fitted_rmse = std::sqrt(squares / static_cast<double>(samples.estimate.size()));
}

}  // namespace

ErrorStats error_stats(const Image& reference, const Image& estimate, const std::vector<double>& ssim_map,
                       const Image& mask) {
  const Samples samples = gather(reference, estimate, ssim_map, mask);
  ErrorStats stats;
  stats.pixels = samples.reference.size();
  if (stats.pixels == 0) return stats;
  stats.nonfinite = samples.nonfinite;
  stats.ssim = samples.ssim_sum / static_cast<double>(stats.pixels);
  add_errors(stats, samples);
  add_fit(stats, samples);
  return stats;
}

}  // namespace aolab
