// Flicker: how much a technique's AO changes from frame to frame where nothing should change but
// the sampling, measured beside the ray-traced reference's own change, so that a technique is
// judged against the truth (a ratio of 1 is as steady as the truth).
#pragma once

#include "image/image.hpp"

#include <cstddef>
#include <span>

namespace aolab {

// Below this per-pixel flicker the reference counts as steady: any change there is the technique's.
inline constexpr double kCalmReferenceFlicker = 0.01;

struct Flicker {
  double flicker = 0;            // the technique's
  double reference_flicker = 0;  // the reference's, measured alike
  double ratio = 0;              // flicker / reference_flicker
  double error_flicker = 0;      // the flicker of (AO - reference)
  double calm_flicker = 0;       // the technique's, over the pixels where the reference's is below 0.01
  std::size_t pixels = 0;
  std::size_t calm_pixels = 0;
};

// 1 where every frame's depth is geometry (below `far`) and no frame's depth is more than
// `tolerance` (relative) from the first frame's: the pixels that show one surface throughout.
Image steady_pixels(std::span<const Image> depths, float far, float tolerance = 0.02f);

// The jitter measure: the mean, over `mask`, of each pixel's temporal standard deviation (over the
// frames, with the N - 1 of a sample). `ao` and `reference` hold one image per frame, of one size.
Flicker jitter_flicker(std::span<const Image> ao, std::span<const Image> reference, const Image& mask);

// Frame-to-frame changes at the same surface point (see reprojection.hpp), NaN where a pixel has
// none. The flicker of a change d is |d| / sqrt(2), the standard deviation per frame that a pixel
// changing by independent noise would have; the measure is its root mean square over every pixel
// of every pair.
class ChangeFlicker {
 public:
  // Counts the pixels where both changes are finite and `mask` (when given) is nonzero.
  void add(const Image& ao_change, const Image& reference_change, const Image* mask = nullptr);
  Flicker result() const;

 private:
  double ao_ = 0, reference_ = 0, error_ = 0, calm_ = 0;  // sums of squared changes
  std::size_t pixels_ = 0, calm_pixels_ = 0;
};

}  // namespace aolab
