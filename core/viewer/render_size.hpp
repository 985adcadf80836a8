// The size the pipeline renders at: the window's framebuffer, or a fixed fraction of it (for slow
// machines), taken up once the window has kept one size for a moment, so that dragging its edge
// does not re-create the render targets every frame.
#pragma once

#include <glm/vec2.hpp>

#include <chrono>
#include <optional>

namespace aolab {

class RenderSize {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr Clock::duration kSettle = std::chrono::milliseconds(150);

  explicit RenderSize(glm::ivec2 first) : current_(first), wanted_(first) {}
  float fraction() const { return fraction_; }
  void set_fraction(float fraction);  // clamped to [0.1, 1]
  // Called each frame with the window's framebuffer size: the size to render at from now on, when
  // that changes.
  std::optional<glm::ivec2> update(glm::ivec2 framebuffer, Clock::time_point now);

 private:
  glm::ivec2 current_;
  glm::ivec2 wanted_;
  Clock::time_point wanted_since_{};
  float fraction_ = 1.0f;
};

}  // namespace aolab
