#include "pipeline/non_finite.hpp"

#include "gl/readback.hpp"

#include <algorithm>
#include <cmath>

namespace aolab {

std::vector<NonFiniteOutput> non_finite_outputs(const PipelineRun& run) {
  std::vector<NonFiniteOutput> found;
  for (const Renderer::Output& output : run.renderer().outputs()) {
    if (output.texture.format == Format::RGBA8) continue;  // normalised: always finite
    const Image image = read_texture(output.texture);
    std::size_t pixels = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += static_cast<std::size_t>(image.channels))
      if (!std::all_of(image.pixels.begin() + static_cast<std::ptrdiff_t>(i),
                       image.pixels.begin() + static_cast<std::ptrdiff_t>(i + image.channels),
                       [](float value) { return std::isfinite(value); }))
        ++pixels;
    if (pixels) found.push_back({output.pass + "." + output.slot, pixels});
  }
  return found;
}

}  // namespace aolab
