// A pass's GL_TIME_ELAPSED queries over the last few frames, read back once the GL has their results,
// so that asking for a time never waits for the GPU.
#pragma once

#include <glad/gl.h>

#include <array>
#include <cstddef>
#include <vector>

namespace aolab {

class TimerRing {
 public:
  TimerRing();
  ~TimerRing();
  TimerRing(const TimerRing&) = delete;
  TimerRing& operator=(const TimerRing&) = delete;

  // Around the pass's GL calls. A frame whose slot is still unread is read first, waiting for it.
  void begin(std::vector<double>& gl_ms);
  void end();
  // The wall clock of the pass just ended: a GL time longer than it is no sample.
  void set_wall_ms(double wall_ms);
  // Appends the plausible times of the finished frames, oldest first; with `wait`, of every frame.
  void collect(std::vector<double>& gl_ms, bool wait);

 private:
  struct Slot {
    GLuint query = 0;
    double wall_ms = 0;
    bool pending = false;
  };
  static constexpr std::size_t kFrames = 4;

  Slot& oldest() { return slots_[(newest_ + 1) % kFrames]; }
  bool read(Slot& slot, std::vector<double>& gl_ms, bool wait);

  std::array<Slot, kFrames> slots_;
  std::size_t newest_ = kFrames - 1;  // the slot of the frame begun last
};

}  // namespace aolab
