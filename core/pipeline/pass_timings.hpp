// Per-frame timing samples of a pipeline, and their medians.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {

// The clock whose figures come first: GL_TIME_ELAPSED on a hardware renderer; the wall clock
// around glFinish on a software one, whose GL time misses its rasterizer threads.
enum class TimingClock { Wall, Gpu };
std::string_view clock_name(TimingClock clock);  // "wall", "gpu"

struct PassTimings {
  std::string name;
  std::string plugin;
  std::vector<double> wall_ms;  // around glFinish: the honest clock on llvmpipe
  std::vector<double> gl_ms;    // GL_TIME_ELAPSED as the driver reports it
  std::map<std::string, std::vector<double>> sections_ms;  // sub-timers inside the pass (wall clock)

  const std::vector<double>& samples(TimingClock clock) const { return clock == TimingClock::Gpu ? gl_ms : wall_ms; }
};

struct FrameTimings {
  TimingClock clock = TimingClock::Wall;
  std::vector<double> frame_ms;  // wall clock
  std::vector<PassTimings> passes;

  void clear();  // drops the samples, keeps the passes (after warm-up frames)

  // The median over frames of the frame's time not spent inside a pass. Per frame, so it cannot
  // come out negative as the frame's median minus the passes' medians can.
  double host_overhead_ms() const;
};

double median(std::vector<double> samples);  // 0 without samples

// A pass's GL_TIME_ELAPSED in ms, or nothing when it cannot be the pass's time: the wall clock
// around the pass encloses its GL work, yet llvmpipe's first query of a context can read the
// machine's uptime.
std::optional<double> plausible_gl_ms(std::uint64_t nanoseconds, double wall_ms);

}  // namespace aolab
