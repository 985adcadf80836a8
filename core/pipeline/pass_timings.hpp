// Per-frame timing samples of a pipeline, and their medians.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace aolab {

struct PassTimings {
  std::string name;
  std::string plugin;
  std::vector<double> wall_ms;  // around glFinish: the honest clock on llvmpipe
  std::vector<double> gl_ms;    // GL_TIME_ELAPSED as the driver reports it
  std::map<std::string, std::vector<double>> sections_ms;  // sub-timers inside the pass
};

struct FrameTimings {
  std::vector<double> frame_ms;
  std::vector<PassTimings> passes;

  void clear();  // drops the samples, keeps the passes (after warm-up frames)
};

double median(std::vector<double> samples);

}  // namespace aolab
