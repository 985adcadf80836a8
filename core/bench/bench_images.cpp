#include "bench/bench_images.hpp"

#include "io/config_values.hpp"
#include "metrics/error_metrics.hpp"

namespace aolab {
namespace {

Image sky_white(Image reference) {
  for (float& value : reference.pixels)
    if (value == kNoGeometry) value = 1.0f;
  return reference;
}

Image signed_error(const Image& reference, const Image& estimate) {
  Image error = estimate;
  for (std::size_t i = 0; i < error.pixels.size(); ++i)
    error.pixels[i] = reference.pixels[i] == kNoGeometry ? 0.5f : 0.5f + 0.5f * (estimate.pixels[i] - reference.pixels[i]);
  return error;
}

}  // namespace

SavedImages save_images(const std::filesystem::path& folder, const Combination& combination, float radius,
                        const Image& reference, const std::vector<AoImage>& images) {
  const std::string set = "images/" + image_set_name(combination);
  std::filesystem::create_directories(folder / set);
  const SavedImages saved{set + "/" + combination.technique, set + "/reference.r" + format_number(radius) + ".png"};
  write_png(folder / saved.reference, sky_white(reference));
  for (const AoImage& image : images) {
    write_png(folder / (saved.prefix + "." + image.pass + ".png"), image.visibility);
    write_png(folder / (saved.prefix + "." + image.pass + ".error.png"), signed_error(reference, image.visibility));
  }
  return saved;
}

}  // namespace aolab
