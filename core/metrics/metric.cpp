#include "metrics/metric.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace aolab {
namespace {

double mean(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

// The mean of f(estimate - reference) over the pixels.
template <class F>
double mean_error(const ErrorSamples& samples, F f) {
  double sum = 0;
  for (std::size_t i = 0; i < samples.reference.size(); ++i) sum += f(samples.estimate[i] - samples.reference[i]);
  return sum / static_cast<double>(samples.reference.size());
}

// Nearest rank: the smallest error that at least 99 % of the pixels do not exceed.
double percentile_99_abs(const ErrorSamples& samples) {
  std::vector<double> errors(samples.reference.size());
  for (std::size_t i = 0; i < errors.size(); ++i) errors[i] = std::abs(samples.estimate[i] - samples.reference[i]);
  const std::size_t rank = (99 * errors.size() + 99) / 100;
  std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(rank - 1), errors.end());
  return errors[rank - 1];
}

struct LinearFit {
  double gain, offset;
};

// Least squares reference ~ gain * estimate + offset; a constant estimate explains nothing, so it
// gets gain 0 and the reference's mean.
LinearFit fit(const ErrorSamples& samples) {
  const auto [lowest, highest] = std::minmax_element(samples.estimate.begin(), samples.estimate.end());
  const double mean_estimate = mean(samples.estimate), mean_reference = mean(samples.reference);
  double covariance = 0, variance = 0;
  for (std::size_t i = 0; i < samples.estimate.size(); ++i) {
    covariance += (samples.estimate[i] - mean_estimate) * (samples.reference[i] - mean_reference);
    variance += (samples.estimate[i] - mean_estimate) * (samples.estimate[i] - mean_estimate);
  }
  const double gain = *lowest == *highest ? 0.0 : covariance / variance;
  return {gain, mean_reference - gain * mean_estimate};
}

double fitted_rmse(const ErrorSamples& samples) {
  const LinearFit line = fit(samples);
  double squares = 0;
  for (std::size_t i = 0; i < samples.estimate.size(); ++i) {
    const double error = line.gain * samples.estimate[i] + line.offset - samples.reference[i];
    squares += error * error;
  }
  return std::sqrt(squares / static_cast<double>(samples.estimate.size()));
}

std::vector<Metric> built_in_metrics() {
  const double kInf = INFINITY;
  return {
      {"rmse", "root mean square of estimate - reference", Better::Lower, 0, 1, 0, true, false,
       [](const ErrorSamples& s) { return std::sqrt(mean_error(s, [](double e) { return e * e; })); }},
      {"mae", "mean of |estimate - reference|", Better::Lower, 0, 1, 0, true, false,
       [](const ErrorSamples& s) { return mean_error(s, [](double e) { return std::abs(e); }); }},
      {"bias", "mean of estimate - reference: above 0 the estimate is too bright", Better::NearZero, -1, 1, 0, true, false,
       [](const ErrorSamples& s) { return mean_error(s, [](double e) { return e; }); }},
      {"p99_abs", "99th percentile of |estimate - reference|", Better::Lower, 0, 1, 0, true, false, percentile_99_abs},
      {"ssim", "mean SSIM, 11x11 Gaussian window (sigma 1.5), C1 = 0.01^2, C2 = 0.03^2", Better::Higher, -1, 1, 1, true, false,
       [](const ErrorSamples& s) { return mean(s.ssim); }},
      {"fit_gain", "gain of the least-squares fit reference ~ gain * estimate + offset", Better::Neither, -kInf, kInf, 1,
       false, false, [](const ErrorSamples& s) { return fit(s).gain; }},
      {"fit_offset", "offset of that fit", Better::Neither, -kInf, kInf, 0, false, false,
       [](const ErrorSamples& s) { return fit(s).offset; }},
      {"fitted_rmse", "RMSE of gain * estimate + offset against the reference: the error's shape, not its level",
       Better::Lower, 0, 1, 0, true, false, fitted_rmse},
      {"nonfinite", "estimates that were NaN or infinite, each counted as an error of -1", Better::Lower, 0, kInf, 0,
       false, true, [](const ErrorSamples& s) { return static_cast<double>(s.nonfinite); }},
  };
}

std::vector<Metric>& declared() {
  static std::vector<Metric> table = built_in_metrics();
  return table;
}

std::string ranking_choices() {
  std::string text;
  for (const Metric& metric : declared())
    if (metric.better != Better::Neither) text += (text.empty() ? "" : ", ") + metric.id;
  return text;
}

}  // namespace

const std::vector<Metric>& metrics() { return declared(); }

std::size_t declare_metric(Metric metric) {
  for (const Metric& existing : declared())
    if (existing.id == metric.id) throw std::invalid_argument("metric '" + metric.id + "' is declared twice");
  declared().push_back(std::move(metric));
  return declared().size() - 1;
}

std::size_t parse_ranking_metric(std::string_view name) {
  for (std::size_t i = 0; i < metrics().size(); ++i)
    if (metrics()[i].id == name && metrics()[i].better != Better::Neither) return i;
  throw std::invalid_argument("unknown metric '" + std::string(name) + "': expected one of " + ranking_choices());
}

std::optional<double> metric_error(const Metric& metric, double value) {
  switch (metric.better) {
    case Better::Lower: return value;
    case Better::Higher: return metric.max - value;
    case Better::NearZero: return std::abs(value);
    case Better::Neither: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace aolab
