#include "cli/watch_loop.hpp"

#include <csignal>
#include <iostream>

namespace aolab {
namespace {

volatile std::sig_atomic_t stop_requested = 0;

// While alive, SIGINT and SIGTERM ask the loop to stop. Without SA_RESTART, a signal also cuts the
// watcher's wait short, so the loop sees it at once.
class StopOnSignals {
 public:
  StopOnSignals() {
    stop_requested = 0;
    struct sigaction action {};
    action.sa_handler = [](int) { stop_requested = 1; };
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_interrupt_);
    sigaction(SIGTERM, &action, &previous_terminate_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &previous_interrupt_, nullptr);
    sigaction(SIGTERM, &previous_terminate_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction previous_interrupt_ {};
  struct sigaction previous_terminate_ {};
};

// Short enough that a signal arriving between two waits is seen soon.
constexpr std::chrono::milliseconds kWaitSlice{250};

void print_changed(const std::vector<std::filesystem::path>& files) {
  std::cout << "changed:";
  for (const std::filesystem::path& file : files) std::cout << ' ' << file.string();
  std::cout << std::endl;
}

}  // namespace

void watch_until_interrupted(LivePipeline& live, const std::function<void()>& render) {
  const StopOnSignals stop_on_signals;
  std::cerr << "aolab: watching the config, its shaders and the plugins; Ctrl-C stops" << std::endl;
  while (!stop_requested) {
    const LivePipeline::Update update = live.poll(kWaitSlice);
    if (update.changed.empty()) continue;
    print_changed(update.changed);
    for (const std::string& error : update.errors) std::cerr << error << std::endl;
    if (update.rebuilt) render();
  }
}

}  // namespace aolab
