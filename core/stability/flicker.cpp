#include "stability/flicker.hpp"

#include <cmath>
#include <stdexcept>

namespace aolab {
namespace {

double ratio_of(double value, double reference) { return reference > 0 ? value / reference : NAN; }

// The sample standard deviation over frames of pixel `i` of `frames`, minus `offsets` when given.
double pixel_std(std::span<const Image> frames, std::span<const Image> offsets, std::size_t i) {
  double sum = 0, sum_squares = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const double value = frames[f].pixels[i] - (offsets.empty() ? 0.0 : offsets[f].pixels[i]);
    sum += value;
    sum_squares += value * value;
  }
  const double n = static_cast<double>(frames.size());
  return std::sqrt(std::max(0.0, (sum_squares - sum * sum / n) / (n - 1)));
}

void check_sequence(std::span<const Image> frames, const Image& like) {
  if (frames.size() < 2) throw std::invalid_argument("flicker needs at least 2 frames");
  for (const Image& frame : frames)
    if (frame.width != like.width || frame.height != like.height || frame.channels != 1)
      throw std::invalid_argument("flicker needs 1-channel frames of one size");
}

}  // namespace

Image steady_pixels(std::span<const Image> depths, float far, float tolerance) {
  check_sequence(depths, depths.front());
  Image mask{depths.front().width, depths.front().height, 1, std::vector<float>(depths.front().pixels.size(), 1.0f)};
  for (std::size_t i = 0; i < mask.pixels.size(); ++i) {
    const float first = depths.front().pixels[i];
    for (const Image& depth : depths) {
      const float z = depth.pixels[i];
      if (!(z < far * 0.9999f) || std::abs(z - first) > tolerance * first) mask.pixels[i] = 0.0f;
    }
  }
  return mask;
}

Flicker jitter_flicker(std::span<const Image> ao, std::span<const Image> reference, const Image& mask) {
  check_sequence(ao, mask);
  check_sequence(reference, mask);
  if (ao.size() != reference.size()) throw std::invalid_argument("flicker needs as many reference frames as AO frames");
  Flicker result;
  double ao_sum = 0, reference_sum = 0, error_sum = 0, calm_sum = 0;
  for (std::size_t i = 0; i < mask.pixels.size(); ++i) {
    if (mask.pixels[i] == 0.0f) continue;
    const double ao_std = pixel_std(ao, {}, i), reference_std = pixel_std(reference, {}, i);
    ao_sum += ao_std;
    reference_sum += reference_std;
    error_sum += pixel_std(ao, reference, i);
    ++result.pixels;
    if (reference_std < kCalmReferenceFlicker) {
      calm_sum += ao_std;
      ++result.calm_pixels;
    }
  }
  const double pixels = static_cast<double>(result.pixels);
  result.flicker = ao_sum / pixels;
  result.reference_flicker = reference_sum / pixels;
  result.ratio = ratio_of(result.flicker, result.reference_flicker);
  result.error_flicker = error_sum / pixels;
  result.calm_flicker = result.calm_pixels ? calm_sum / static_cast<double>(result.calm_pixels) : NAN;
  return result;
}

void ChangeFlicker::add(const Image& ao_change, const Image& reference_change, const Image* mask) {
  for (std::size_t i = 0; i < ao_change.pixels.size(); ++i) {
    const double a = ao_change.pixels[i], r = reference_change.pixels[i];
    if (!std::isfinite(a) || !std::isfinite(r) || (mask && mask->pixels[i] == 0.0f)) continue;
    ao_ += a * a;
    reference_ += r * r;
    error_ += (a - r) * (a - r);
    ++pixels_;
    if (std::abs(r) / std::sqrt(2.0) < kCalmReferenceFlicker) {
      calm_ += a * a;
      ++calm_pixels_;
    }
  }
}

Flicker ChangeFlicker::result() const {
  // sqrt(sum / (2 n)): the root mean square of |d| / sqrt(2).
  const auto rms = [](double sum, std::size_t count) { return count ? std::sqrt(sum / (2.0 * static_cast<double>(count))) : NAN; };
  Flicker result;
  result.flicker = rms(ao_, pixels_);
  result.reference_flicker = rms(reference_, pixels_);
  result.ratio = ratio_of(result.flicker, result.reference_flicker);
  result.error_flicker = rms(error_, pixels_);
  result.calm_flicker = rms(calm_, calm_pixels_);
  result.pixels = pixels_;
  result.calm_pixels = calm_pixels_;
  return result;
}

}  // namespace aolab
