#include "pipeline/timer_ring.hpp"

#include "pipeline/pass_timings.hpp"

namespace aolab {

TimerRing::TimerRing() {
  for (Slot& slot : slots_) glCreateQueries(GL_TIME_ELAPSED, 1, &slot.query);
}

TimerRing::~TimerRing() {
  for (Slot& slot : slots_) glDeleteQueries(1, &slot.query);
}

void TimerRing::begin(std::vector<double>& gl_ms) {
  Slot& slot = oldest();
  if (slot.pending) read(slot, gl_ms, true);
  newest_ = (newest_ + 1) % kFrames;
  glBeginQuery(GL_TIME_ELAPSED, slot.query);
}

void TimerRing::end() {
  glEndQuery(GL_TIME_ELAPSED);
  slots_[newest_].pending = true;
}

void TimerRing::set_wall_ms(double wall_ms) { slots_[newest_].wall_ms = wall_ms; }

void TimerRing::collect(std::vector<double>& gl_ms, bool wait) {
  for (std::size_t i = 1; i <= kFrames; ++i) {
    Slot& slot = slots_[(newest_ + i) % kFrames];
    if (slot.pending && !read(slot, gl_ms, wait)) return;  // later frames finish later
  }
}

bool TimerRing::read(Slot& slot, std::vector<double>& gl_ms, bool wait) {
  if (!wait) {
    GLint available = GL_FALSE;
    glGetQueryObjectiv(slot.query, GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) return false;
  }
  GLuint64 nanoseconds = 0;
  glGetQueryObjectui64v(slot.query, GL_QUERY_RESULT, &nanoseconds);
  slot.pending = false;
  if (const std::optional<double> ms = plausible_gl_ms(nanoseconds, slot.wall_ms)) gl_ms.push_back(*ms);
  return true;
}

}  // namespace aolab
