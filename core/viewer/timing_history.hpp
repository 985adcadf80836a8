// The last few hundred frames' timings of every pass, for the viewer's rolling plots. Follows the
// passes by name, so a rebuilt pipeline keeps the history of the passes it still has.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "pipeline/pass_timings.hpp"

namespace aolab {

class TimingHistory {
 public:
  static constexpr std::size_t kFrames = 240;

  struct Series {
    std::string name;
    std::string plugin;
    std::deque<float> wall_ms;
    std::deque<float> gl_ms;
  };

  // Takes the newest frame from `timings` and empties it, so the renderer's samples never grow.
  void add(FrameTimings& timings);
  const std::vector<Series>& passes() const { return passes_; }
  const std::deque<float>& frame_ms() const { return frame_ms_; }

 private:
  std::vector<Series> passes_;
  std::deque<float> frame_ms_;
};

// Values of a series as the contiguous floats ImGui::PlotLines takes.
std::vector<float> plot_values(const std::deque<float>& series);

}  // namespace aolab
