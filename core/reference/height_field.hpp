// The depth buffer taken as a height field, as a perfect screen-space method sees the scene: each
// pixel is the plane through its surface point with its geometric normal, covering the pixel's
// square on screen (so a flat surface stays exactly flat, with no staircase of pixel depths to
// occlude itself), sky is empty, and nothing exists off screen or behind the near plane. Where a
// surface bends between two pixels, each plane extended over its square juts out in front of its
// neighbour's at a convex edge; a point there is behind the surface only when it is behind the
// neighbour's plane too, so the field has no steps a grazing ray could pass behind. A second layer
// (the surfaces the G-buffer's depth2 holds) is a second such field behind the first: a point is
// inside the scene where it lies behind either layer's surface by less than the thickness, so the
// interval past the first layer's thickness and before the second's surface is open.
#pragma once

#include "reference/pixel_geometry.hpp"

#include <optional>
#include <vector>

namespace aolab {

class HeightField {
 public:
  // `layers`: the first as surface_points returns it for `camera` at width x height, the second (if
  // any) as second_layer_points does.
  HeightField(const std::vector<const SurfaceLayer*>& layers, const Camera& camera, int width, int height);

  const glm::mat4& view() const { return view_; }

  // The distance along a view-space ray (unit direction) at which it first passes behind a layer's
  // surface by less than `thickness`, sampled every `step_px` pixels of its projection; empty
  // when it stays in front within `length`, or leaves the screen or the near plane first.
  std::optional<float> first_hit(glm::vec3 origin, glm::vec3 direction, float length, float thickness,
                                 float step_px) const;

 private:
  glm::vec2 to_pixels(glm::vec3 view_point) const;
  using Planes = std::vector<glm::vec4>;  // view space: xyz the normal n, w = n . p; all zero where none
  // The view depth at which the eye ray through `point` meets pixel (x, y)'s plane; empty where
  // the layer has none and where the plane, extended, does not face that ray.
  std::optional<float> surface_depth(const Planes& layer, glm::vec3 point, int x, int y) const;
  // How far (metres of view depth) `point`, which projects to `pixel` in pixel (x, y), lies behind
  // the layer's surface: behind that pixel's plane and the planes of the neighbours nearest `pixel`
  // that continue its surface there; <= 0 in front.
  float depth_behind(const Planes& layer, glm::vec3 point, glm::vec2 pixel, int x, int y) const;
  bool blocks(glm::vec3 point, glm::vec2 pixel, int x, int y, float thickness) const;

  glm::mat4 view_;
  glm::mat4 projection_;
  float near_;
  int width_;
  int height_;
  std::vector<Planes> layers_;
};

}  // namespace aolab
