#include "stability/banding.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <complex>
#include <vector>

namespace aolab {
namespace {

constexpr int kMinRows = 8;
constexpr int kSlowestPeriodDivisor = 4;  // periods up to a quarter of the rows

// The mean of each row over the mask, NaN for a row with fewer than a quarter of its pixels in it.
std::vector<double> row_means(const Image& values, const Image& mask) {
  std::vector<double> means(static_cast<std::size_t>(values.height), NAN);
  for (int y = 0; y < values.height; ++y) {
    double sum = 0;
    int count = 0;
    for (int x = 0; x < values.width; ++x)
      if (mask.at(x, y) != 0.0f && std::isfinite(values.at(x, y))) {
        sum += values.at(x, y);
        ++count;
      }
    if (count * 4 >= values.width && count > 0) means[static_cast<std::size_t>(y)] = sum / count;
  }
  return means;
}

std::vector<double> longest_finite_run(const std::vector<double>& means) {
  std::size_t best_start = 0, best_length = 0;
  for (std::size_t start = 0; start < means.size();) {
    std::size_t end = start;
    while (end < means.size() && std::isfinite(means[end])) ++end;
    if (end - start > best_length) best_start = start, best_length = end - start;
    start = end + 1;
  }
  return {means.begin() + static_cast<std::ptrdiff_t>(best_start),
          means.begin() + static_cast<std::ptrdiff_t>(best_start + best_length)};
}

void remove_line(std::vector<double>& series) {
  const double n = static_cast<double>(series.size());
  double mean_x = (n - 1) / 2, mean_y = 0;
  for (double value : series) mean_y += value / n;
  double covariance = 0, variance = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    covariance += (static_cast<double>(i) - mean_x) * (series[i] - mean_y);
    variance += (static_cast<double>(i) - mean_x) * (static_cast<double>(i) - mean_x);
  }
  const double slope = covariance / variance;
  for (std::size_t i = 0; i < series.size(); ++i) series[i] -= mean_y + slope * (static_cast<double>(i) - mean_x);
}

double amplitude(const std::vector<double>& series, int frequency) {
  std::complex<double> sum = 0;
  const double n = static_cast<double>(series.size());
  for (std::size_t i = 0; i < series.size(); ++i)
    sum += series[i] * std::polar(1.0, -2.0 * glm::pi<double>() * frequency * static_cast<double>(i) / n);
  return 2.0 * std::abs(sum) / n;
}

}  // namespace

Banding row_banding(const Image& values, const Image& mask) {
  std::vector<double> series = longest_finite_run(row_means(values, mask));
  Banding banding;
  banding.rows = static_cast<int>(series.size());
  if (banding.rows < kMinRows) return banding;
  remove_line(series);
  for (int frequency = kSlowestPeriodDivisor; 2 * frequency < banding.rows; ++frequency)
    if (const double a = amplitude(series, frequency); a > banding.peak_amplitude) {
      banding.peak_amplitude = a;
      banding.peak_period_rows = static_cast<double>(banding.rows) / frequency;
    }
  return banding;
}

}  // namespace aolab
