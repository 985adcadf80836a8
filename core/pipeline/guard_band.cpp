#include "pipeline/guard_band.hpp"

#include <cmath>

namespace aolab {

namespace {

int band_pixels(int size, double fraction) {
  const double blocks = std::ceil(fraction * size / kGuardBandAlignment);
  return static_cast<int>(blocks) * kGuardBandAlignment;
}

// The band of a texture `texture_size` wide where the frame's is `frame_size` with `band` per side.
int scaled_band(int band, int frame_size, int texture_size) {
  return static_cast<int>(std::lround(static_cast<double>(band) * texture_size / frame_size));
}

}  // namespace

EnlargedFrame enlarged_frame(int width, int height, double fraction) {
  const int band_x = band_pixels(width, fraction), band_y = band_pixels(height, fraction);
  return {width + 2 * band_x, height + 2 * band_y, band_x, band_y};
}

Camera widen_for_guard_band(const Camera& camera, const EnlargedFrame& frame) {
  const float scale_x = static_cast<float>(frame.visible_width()) / static_cast<float>(frame.width);
  const float scale_y = static_cast<float>(frame.visible_height()) / static_cast<float>(frame.height);
  Camera widened = camera;
  for (int column = 0; column < 4; ++column) {
    widened.projection[column][0] *= scale_x;
    widened.projection[column][1] *= scale_y;
  }
  widened.fov_y_rad = 2.0f * std::atan(std::tan(camera.fov_y_rad * 0.5f) / scale_y);
  return widened;
}

PixelRectangle visible_rectangle(const EnlargedFrame& frame, int texture_width, int texture_height) {
  const int x = scaled_band(frame.band_x, frame.width, texture_width);
  const int y = scaled_band(frame.band_y, frame.height, texture_height);
  return {x, y, texture_width - 2 * x, texture_height - 2 * y};
}

}  // namespace aolab
