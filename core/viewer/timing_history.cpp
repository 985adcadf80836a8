#include "viewer/timing_history.hpp"

#include <algorithm>

namespace aolab {

namespace {

void push(std::deque<float>& series, const std::vector<double>& samples) {
  if (samples.empty()) return;
  series.push_back(static_cast<float>(samples.back()));
  if (series.size() > TimingHistory::kFrames) series.pop_front();
}

}  // namespace

void TimingHistory::add(FrameTimings& timings) {
  std::vector<Series> current;
  for (const PassTimings& pass : timings.passes) {
    const auto known =
        std::find_if(passes_.begin(), passes_.end(), [&](const Series& s) { return s.name == pass.name; });
    Series series = known != passes_.end() && known->plugin == pass.plugin ? std::move(*known)
                                                                           : Series{pass.name, pass.plugin, {}, {}};
    push(series.wall_ms, pass.wall_ms);
    push(series.gl_ms, pass.gl_ms);
    current.push_back(std::move(series));
  }
  passes_ = std::move(current);
  push(frame_ms_, timings.frame_ms);
  timings.clear();
}

std::vector<float> plot_values(const std::deque<float>& series) { return {series.begin(), series.end()}; }

}  // namespace aolab
