#include "viewer/render_size.hpp"

#include <algorithm>
#include <cmath>

namespace aolab {

void RenderSize::set_fraction(float fraction) { fraction_ = std::clamp(fraction, 0.1f, 1.0f); }

std::optional<glm::ivec2> RenderSize::update(glm::ivec2 framebuffer, Clock::time_point now) {
  const glm::ivec2 wanted(std::max(1, static_cast<int>(std::lround(static_cast<float>(framebuffer.x) * fraction_))),
                          std::max(1, static_cast<int>(std::lround(static_cast<float>(framebuffer.y) * fraction_))));
  if (wanted != wanted_) {
    wanted_ = wanted;
    wanted_since_ = now;
  }
  if (wanted_ == current_ || now - wanted_since_ < kSettle) return std::nullopt;
  current_ = wanted_;
  return current_;
}

}  // namespace aolab
