#include "metrics/ssim.hpp"

#include "metrics/error_stats.hpp"

#include <array>
#include <cmath>

namespace aolab {

namespace {

constexpr int kRadius = 5;  // 11x11 window
constexpr double kSigma = 1.5;
constexpr double kC1 = 0.01 * 0.01;
constexpr double kC2 = 0.03 * 0.03;

std::array<double, 2 * kRadius + 1> gaussian_weights() {
  std::array<double, 2 * kRadius + 1> weights;
  for (int i = -kRadius; i <= kRadius; ++i) weights[i + kRadius] = std::exp(-i * i / (2 * kSigma * kSigma));
  return weights;
}

// Gaussian-weighted sums over each pixel's window, clipped to the image. The 2D Gaussian is the
// product of two 1D ones, so a pass along rows then one along columns gives the same sums.
std::vector<double> window_sums(const std::vector<double>& values, int width, int height) {
  static const auto weights = gaussian_weights();
  auto pass = [&](const std::vector<double>& in, int dx, int dy) {
    std::vector<double> out(in.size(), 0.0);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (int k = -kRadius; k <= kRadius; ++k) {
          const int sx = x + k * dx, sy = y + k * dy;
          if (sx < 0 || sy < 0 || sx >= width || sy >= height) continue;
          out[static_cast<std::size_t>(y) * width + x] += weights[k + kRadius] * in[static_cast<std::size_t>(sy) * width + sx];
        }
    return out;
  };
  return pass(pass(values, 1, 0), 0, 1);
}

struct Moments {
  std::vector<double> weight, x, y, xx, yy, xy;
};

Moments masked_moments(const Image& reference, const Image& estimate, const Image& mask) {
  const std::size_t n = mask.pixels.size();
  Moments m{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
            std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    if (mask.pixels[i] == 0) continue;
    const double x = reference.pixels[i], y = usable_estimate(reference.pixels[i], estimate.pixels[i]);
    m.weight[i] = 1;
    m.x[i] = x;
    m.y[i] = y;
    m.xx[i] = x * x;
    m.yy[i] = y * y;
    m.xy[i] = x * y;
  }
  for (std::vector<double>* moment : {&m.weight, &m.x, &m.y, &m.xx, &m.yy, &m.xy})
    *moment = window_sums(*moment, mask.width, mask.height);
  return m;
}

}  // namespace

std::vector<double> masked_ssim_map(const Image& reference, const Image& estimate, const Image& mask) {
  const Moments m = masked_moments(reference, estimate, mask);
  std::vector<double> ssim(mask.pixels.size(), 0.0);
  for (std::size_t i = 0; i < ssim.size(); ++i) {
    if (mask.pixels[i] == 0) continue;
    const double w = m.weight[i];
    const double mean_x = m.x[i] / w, mean_y = m.y[i] / w;
    const double variance_x = m.xx[i] / w - mean_x * mean_x;
    const double variance_y = m.yy[i] / w - mean_y * mean_y;
    const double covariance = m.xy[i] / w - mean_x * mean_y;
    ssim[i] = (2 * mean_x * mean_y + kC1) * (2 * covariance + kC2) /
              ((mean_x * mean_x + mean_y * mean_y + kC1) * (variance_x + variance_y + kC2));
  }
  return ssim;
}

}  // namespace aolab
