#include "viewer/reference_job.hpp"

namespace aolab {

namespace {

struct Cancelled {};

}  // namespace

ReferenceJob::~ReferenceJob() { cancel(); }

void ReferenceJob::cancel() {
  cancelled_ = true;
  if (thread_.joinable()) thread_.join();
  cancelled_ = false;
}

void ReferenceJob::start(ReferenceRequest request) {
  cancel();
  take_result();  // one left over from the trace before is not this one's
  running_ = true;
  progress_ = 0.0f;
  thread_ = std::jthread([this, request = std::move(request)] {
    const ReferenceProgress report = [this](int done, int total) {
      if (cancelled_) throw Cancelled{};
      progress_ = static_cast<float>(done) / static_cast<float>(total);
    };
    std::optional<RunReference> reference;
    std::optional<std::string> error;
    try {
      reference = resolve_reference(request, report);
    } catch (const Cancelled&) {
    } catch (const std::exception& failure) {
      error = failure.what();
    }
    std::lock_guard lock(mutex_);
    if (reference) result_ = std::move(reference);
    if (error) error_ = std::move(error);
    running_ = false;
  });
}

std::optional<RunReference> ReferenceJob::take_result() {
  std::lock_guard lock(mutex_);
  return std::exchange(result_, std::nullopt);
}

std::optional<std::string> ReferenceJob::take_error() {
  std::lock_guard lock(mutex_);
  return std::exchange(error_, std::nullopt);
}

}  // namespace aolab
