#include "pipeline/pass_timings.hpp"

#include <algorithm>
#include <utility>

namespace aolab {

std::string_view clock_name(TimingClock clock) { return clock == TimingClock::Gpu ? "gpu" : "wall"; }

void FrameTimings::clear() {
  frame_ms.clear();
  for (PassTimings& pass : passes) {
    pass.wall_ms.clear();
    pass.gl_ms.clear();
    pass.sections_ms.clear();
  }
}

double FrameTimings::host_overhead_ms() const {
  std::vector<double> overheads(frame_ms);
  for (const PassTimings& pass : passes)
    for (std::size_t frame = 0; frame < overheads.size() && frame < pass.wall_ms.size(); ++frame)
      overheads[frame] -= pass.wall_ms[frame];
  return median(std::move(overheads));
}

double median(std::vector<double> samples) {
  if (samples.empty()) return 0.0;
  const auto middle = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2);
  std::nth_element(samples.begin(), middle, samples.end());
  if (samples.size() % 2) return *middle;
  return (*middle + *std::max_element(samples.begin(), middle)) / 2.0;
}

std::optional<double> plausible_gl_ms(std::uint64_t nanoseconds, double wall_ms) {
  constexpr double kClockSlackMs = 1.0;  // the two clocks are read at slightly different moments
  const double gl_ms = static_cast<double>(nanoseconds) * 1e-6;
  if (gl_ms > 2 * wall_ms + kClockSlackMs) return std::nullopt;
  return gl_ms;
}

}  // namespace aolab
