#include "pipeline/foveation_tiles.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace aolab {
namespace {

// As view_position (common/view_space.glsl) at depth 1: the view ray through target pixel p.
class PixelRays {
 public:
  PixelRays(const Camera& camera, int target_width, int target_height) {
    const glm::dvec2 focal(camera.projection[0][0], camera.projection[1][1]);
    const glm::dvec2 offset(camera.projection[2][0], camera.projection[2][1]);
    scale_ = 2.0 / (glm::dvec2(target_width, target_height) * focal);
    shift_ = (offset - 1.0) / focal;
  }
  glm::dvec3 operator()(glm::dvec2 pixel) const { return {pixel * scale_ + shift_, -1.0}; }
  glm::dvec2 pixel_of(glm::dvec3 ray) const { return (glm::dvec2(ray) / -ray.z - shift_) / scale_; }

 private:
  glm::dvec2 scale_, shift_;
};

double cosine(glm::dvec3 ray, glm::dvec3 unit) { return glm::dot(ray, unit) / glm::length(ray); }

// The largest cosine to `unit` of a ray on the segment from `a` to `b`: along a line the angle to a
// direction falls to one minimum and rises again, so it is at an end or where the derivative of
// dot(r, unit) / |r| vanishes.
double largest_cosine(glm::dvec3 a, glm::dvec3 b, glm::dvec3 unit) {
  const glm::dvec3 u = b - a;
  double best = std::max(cosine(a, unit), cosine(b, unit));
  const double du = glm::dot(unit, u), da = glm::dot(unit, a), au = glm::dot(a, u);
  const double denominator = du * au - da * glm::dot(u, u);
  if (denominator == 0) return best;
  const double t = (da * au - du * glm::dot(a, a)) / denominator;
  if (t > 0 && t < 1) best = std::max(best, cosine(a + t * u, unit));
  return best;
}

}  // namespace

glm::dvec3 foveation_center_ray(const Foveation& foveation, const Camera& camera, int target_width, int target_height,
                                const PixelRectangle& visible) {
  const glm::dvec2 center_pixel = glm::dvec2(visible.x, visible.y) +
                                  glm::dvec2(foveation.center) * glm::dvec2(visible.width, visible.height);
  return glm::normalize(PixelRays(camera, target_width, target_height)(center_pixel));
}

double smallest_eccentricity(const Camera& camera, int target_width, int target_height, glm::dvec3 center_ray, int x0,
                             int y0, int x1, int y1) {
  const PixelRays rays(camera, target_width, target_height);
  const glm::dvec2 low(x0 + 0.5, y0 + 0.5), high(x1 - 0.5, y1 - 0.5);
  // Inside the rectangle the angle has one minimum, zero, on the centre's ray; else it lies on an edge.
  const glm::dvec2 center = rays.pixel_of(center_ray);
  if (glm::all(glm::greaterThanEqual(center, low)) && glm::all(glm::lessThanEqual(center, high))) return 0;
  const glm::dvec3 corners[] = {rays(low), rays({high.x, low.y}), rays(high), rays({low.x, high.y})};
  double best = -1;
  for (int i = 0; i < 4; ++i) best = std::max(best, largest_cosine(corners[i], corners[(i + 1) % 4], center_ray));
  return std::acos(std::clamp(best, -1.0, 1.0));
}

double foveated_share(const Foveation& foveation, double eccentricity) {
  const double inner = glm::radians(foveation.inner_deg), outer = glm::radians(foveation.outer_deg);
  const double outward = std::clamp((eccentricity - inner) / (outer - inner), 0.0, 1.0);
  return 1.0 / (1.0 + outward * (1.0 / foveation.min_fraction - 1.0));
}

int foveated_count(int full, double share) { return std::max(1, static_cast<int>(std::ceil(full * share - 1e-3))); }

std::vector<FoveationTiles> foveation_tiles(const Foveation& foveation, const Camera& camera, int target_width,
                                            int target_height, const PixelRectangle& visible, int full_count) {
  const glm::dvec3 center_ray = foveation_center_ray(foveation, camera, target_width, target_height, visible);
  std::map<int, FoveationTiles, std::greater<>> groups;
  const glm::vec2 to_device(2.0f / static_cast<float>(target_width), 2.0f / static_cast<float>(target_height));
  for (int y0 = 0; y0 < target_height; y0 += kFoveationTileSize)
    for (int x0 = 0; x0 < target_width; x0 += kFoveationTileSize) {
      const int x1 = std::min(x0 + kFoveationTileSize, target_width), y1 = std::min(y0 + kFoveationTileSize, target_height);
      const double eccentricity = smallest_eccentricity(camera, target_width, target_height, center_ray, x0, y0, x1, y1);
      const int count = foveated_count(full_count, foveated_share(foveation, eccentricity));
      FoveationTiles& group = groups[count];
      group.count = count;
      group.centers.push_back((glm::vec2(x0, y0) + 0.5f * kFoveationTileSize) * to_device - 1.0f);
    }
  std::vector<FoveationTiles> result;
  for (auto& [count, group] : groups) result.push_back(std::move(group));
  return result;
}

std::string foveated_share_define(int count, int full_count) {
  char text[48];
  std::snprintf(text, sizeof text, "FOVEATED_SHARE %.9g", static_cast<double>(count) / full_count);
  std::string define = text;
  if (define.find_first_of(".e", define.find(' ')) == std::string::npos) define += ".0";
  return define;
}

}  // namespace aolab
