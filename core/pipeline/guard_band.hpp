// The guard band: a margin rendered around the visible frame so that screen-space passes see the
// occluders just off screen. Every pass renders the enlarged frame through a projection widened to
// match at the same pixel size, so the visible pixels keep their centres; what a run reads back
// (images, metrics, the reference) is the visible rectangle alone.
#pragma once

#include <aolab/host.hpp>

namespace aolab {

// Each side's band is rounded up to a multiple of this many pixels, so that the halved levels of
// the enlarged frame keep the visible frame's texels: MSSAO's levels down to 1/32 of the size, and
// the depth pyramid (whose texel picks alternate with the texel's parity) through 5 levels.
inline constexpr int kGuardBandAlignment = 32;

// The frame the passes render: the visible one with `band_x` columns added on the left and on the
// right, and `band_y` rows on the bottom and on the top.
struct EnlargedFrame {
  int width = 0;
  int height = 0;
  int band_x = 0;
  int band_y = 0;

  int visible_width() const { return width - 2 * band_x; }
  int visible_height() const { return height - 2 * band_y; }
  bool has_band() const { return band_x > 0 || band_y > 0; }
  // The band's share of the enlarged width and height, on each side.
  glm::vec2 band_fraction() const {
    return {static_cast<float>(band_x) / static_cast<float>(width), static_cast<float>(band_y) / static_cast<float>(height)};
  }
};

// `fraction` of the visible width and of the height on each side, each rounded up to a multiple of
// kGuardBandAlignment pixels; 0 adds nothing.
EnlargedFrame enlarged_frame(int width, int height, double fraction);

// `camera` (made for the visible frame) widened to the enlarged frame at the same pixel size. The
// clip-space x and y are scaled, so an offset of the projection in pixels (jitter) stays one.
Camera widen_for_guard_band(const Camera& camera, const EnlargedFrame& frame);

// Where the visible frame lies in a texture that covers the enlarged frame at any scale.
struct PixelRectangle {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};
PixelRectangle visible_rectangle(const EnlargedFrame& frame, int texture_width, int texture_height);

}  // namespace aolab
