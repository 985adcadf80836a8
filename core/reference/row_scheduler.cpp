#include "reference/row_scheduler.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace aolab {

namespace {

// Rows go to the workers one at a time; the calling thread reports progress until every worker
// has stopped (out of rows, or after the first error, which stops the others too; a progress
// callback that throws is such an error).
class RowScheduler {
 public:
  explicit RowScheduler(int rows) : rows_(rows) {}

  int next_row() { return next_.fetch_add(1); }
  void finish_row() {
    std::lock_guard lock(mutex_);
    ++done_;
    changed_.notify_one();
  }
  void fail(std::exception_ptr error) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = error;
    next_ = rows_;
    changed_.notify_one();
  }
  void wait(const ReferenceProgress& progress, int workers) {
    std::unique_lock lock(mutex_);
    while (stopped_ < workers) {
      changed_.wait_for(lock, std::chrono::milliseconds(250));
      if (!progress) continue;
      try {
        progress(done_, rows_);
      } catch (...) {  // the caller cancels: the workers stop after their current row
        if (!error_) error_ = std::current_exception();
        next_ = rows_;
      }
    }
  }
  void worker_stopped() {
    std::lock_guard lock(mutex_);
    ++stopped_;
    changed_.notify_one();
  }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  const int rows_;
  std::atomic<int> next_{0};
  std::mutex mutex_;
  std::condition_variable changed_;
  int done_ = 0;
  int stopped_ = 0;
  std::exception_ptr error_;
};

}  // namespace

void trace_rows(int rows, const ReferenceProgress& progress, const std::function<RowWork()>& make_worker) {
  RowScheduler scheduler(rows);
  auto work = [&] {
    try {
      const RowWork row_work = make_worker();
      for (int y = scheduler.next_row(); y < rows; y = scheduler.next_row()) {
        row_work(y);
        scheduler.finish_row();
      }
    } catch (...) {
      scheduler.fail(std::current_exception());
    }
    scheduler.worker_stopped();
  };
  const int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::jthread> threads;
  for (int i = 0; i < workers; ++i) threads.emplace_back(work);
  scheduler.wait(progress, workers);
  threads.clear();
  scheduler.rethrow();
  if (progress) progress(rows, rows);
}

}  // namespace aolab
