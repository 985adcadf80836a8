// A rectangle of window pixels in GL's convention (x right, y up from the bottom row), and what is
// left of one rectangle once another is taken out of it: the parts of the window the image shows in.
#pragma once

#include <vector>

namespace aolab {

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the pixels [x0, x1) x [y0, y1)
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const PixelRect&) const = default;
};

PixelRect intersection(const PixelRect& a, const PixelRect& b);
// `from` less `hole`: at most four rectangles that do not overlap (none when the hole covers it).
std::vector<PixelRect> subtract(const PixelRect& from, const PixelRect& hole);

}  // namespace aolab
