// Progress of long work on stderr: a bar redrawn in place on a terminal, a line per tenth otherwise
// (so logs stay short), with the time left estimated from the rate so far.
#pragma once

#include <chrono>
#include <string>

namespace aolab {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  // `note` follows the time left, e.g. the best value so far.
  void update(long done, long total, const std::string& note = {});
  void finish();  // ends the bar's line, if it drew one

 private:
  std::string label_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  int last_tenth_ = 0;
  bool drawn_ = false;
};

}  // namespace aolab
