#include "viewer/pixel_rect.hpp"

#include <algorithm>

namespace aolab {

PixelRect intersection(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// Full-height columns left and right of the hole, then the rows below and above it between them.
std::vector<PixelRect> subtract(const PixelRect& from, const PixelRect& hole) {
  const PixelRect cut = intersection(from, hole);
  if (cut.empty()) return from.empty() ? std::vector<PixelRect>{} : std::vector<PixelRect>{from};
  std::vector<PixelRect> parts;
  for (const PixelRect& part : {PixelRect{from.x0, from.y0, cut.x0, from.y1}, PixelRect{cut.x1, from.y0, from.x1, from.y1},
                                PixelRect{cut.x0, from.y0, cut.x1, cut.y0}, PixelRect{cut.x0, cut.y1, cut.x1, from.y1}})
    if (!part.empty()) parts.push_back(part);
  return parts;
}

}  // namespace aolab
