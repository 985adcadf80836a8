// The viewer's ray-traced reference, traced (or read from the cache) on a thread of its own so
// that the render stays live. One trace at a time; starting another cancels the one running.
#pragma once

#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "reference/run_reference.hpp"

namespace aolab {

class ReferenceJob {
 public:
  ReferenceJob() = default;
  ~ReferenceJob();
  ReferenceJob(const ReferenceJob&) = delete;
  ReferenceJob& operator=(const ReferenceJob&) = delete;

  void start(ReferenceRequest request);
  bool running() const { return running_; }
  float progress() const { return progress_; }  // [0, 1] of the trace running
  // The finished reference, once; or the error that stopped it.
  std::optional<RunReference> take_result();
  std::optional<std::string> take_error();

 private:
  void cancel();

  std::jthread thread_;
  std::atomic<bool> running_ = false;
  std::atomic<bool> cancelled_ = false;
  std::atomic<float> progress_ = 0.0f;
  std::mutex mutex_;
  std::optional<RunReference> result_;
  std::optional<std::string> error_;
};

}  // namespace aolab
