#include "pipeline/pass_timings.hpp"

#include <algorithm>

namespace aolab {

void FrameTimings::clear() {
  frame_ms.clear();
  for (PassTimings& pass : passes) {
    pass.wall_ms.clear();
    pass.gl_ms.clear();
    pass.sections_ms.clear();
  }
}

double median(std::vector<double> samples) {
  if (samples.empty()) return 0.0;
  const auto middle = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2);
  std::nth_element(samples.begin(), middle, samples.end());
  if (samples.size() % 2) return *middle;
  return (*middle + *std::max_element(samples.begin(), middle)) / 2.0;
}

}  // namespace aolab
