#include "metrics/error_metrics.hpp"
#include "metrics/error_stats.hpp"
#include "metrics/regions.hpp"
#include "metrics/ssim.hpp"

#include <stdexcept>

namespace aolab {

namespace {

std::string size_text(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height) + " with " +
         std::to_string(image.channels) + " channel(s)";
}

void require_like_reference(const Image& reference, const Image& image, const std::string& what) {
  if (image.channels != 1 || image.width != reference.width || image.height != reference.height)
    throw std::invalid_argument(what + " is " + size_text(image) + ", the reference " + size_text(reference) +
                                ": both must be 1-channel images of one size");
}

// Where `geometry` says so and the reference is not sky.
Image counted_pixels(const Image& reference, const Image& geometry) {
  Image counted = geometry_mask(reference);
  for (std::size_t i = 0; i < counted.pixels.size(); ++i)
    if (geometry.pixels[i] == 0) counted.pixels[i] = 0.0f;
  return counted;
}

}  // namespace

AoComparison compare_ao(const Image& reference, const Image& estimate, const Image& geometry, const Image* depth,
                        const CompareOptions& options) {
  if (reference.channels != 1) throw std::invalid_argument("the reference must be a 1-channel image");
  require_like_reference(reference, estimate, "the estimate");
  require_like_reference(reference, geometry, "the geometry mask");
  if (depth) require_like_reference(reference, *depth, "the depth image");

  const Image counted = counted_pixels(reference, geometry);
  const std::vector<double> ssim = masked_ssim_map(reference, estimate, counted);
  auto stats = [&](const Image& mask) { return error_stats(reference, estimate, ssim, mask); };
  AoComparison comparison{stats(counted), {}};
  if (depth)
    comparison.regions.push_back(
        {"silhouette", stats(silhouette_band(counted, *depth, options.silhouette_band_px, options.depth_jump))});
  comparison.regions.push_back({"border", stats(border_band(counted, options.border_fraction))});
  comparison.regions.push_back({"open_floor", stats(open_floor(counted, reference))});
  return comparison;
}

}  // namespace aolab
