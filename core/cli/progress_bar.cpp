#include "cli/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace aolab {

namespace {

constexpr int kBarWidth = 30;

std::string time_left(double elapsed_seconds, long done, long total) {
  if (done == 0) return "?";
  const double seconds = elapsed_seconds * static_cast<double>(total - done) / static_cast<double>(done);
  char text[32];
  if (seconds < 90) std::snprintf(text, sizeof text, "%.0f s", seconds);
  else std::snprintf(text, sizeof text, "%.0f min", seconds / 60);
  return text;
}

}  // namespace

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), terminal_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(long done, long total, const std::string& note) {
  if (total <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const int tenth = static_cast<int>(10 * done / total);
  if (terminal_ ? now - last_draw_ < std::chrono::milliseconds(100) && done < total : tenth <= last_tenth_) return;
  last_draw_ = now;
  last_tenth_ = tenth;
  const int filled = static_cast<int>(kBarWidth * done / total);
  std::fprintf(stderr, "%s%s [%s%s] %3ld%%, %s left%s%s%s", terminal_ ? "\r" : "", label_.c_str(),
               std::string(filled, '#').c_str(), std::string(kBarWidth - filled, '.').c_str(), 100 * done / total,
               time_left(elapsed, done, total).c_str(), note.empty() ? "" : ", ", note.c_str(),
               terminal_ ? "\033[K" : "\n");
  drawn_ = true;
}

void ProgressBar::finish() {
  if (terminal_ && drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace aolab
