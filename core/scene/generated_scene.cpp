#include "scene/generated_scene.hpp"

#include "scene/mesh_ops.hpp"
#include "scene/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace aolab {
namespace {

constexpr int kGrid = 8;  // kGrid * kGrid = kGeneratedTori
constexpr float kSpacing = 1.2f, kRadius = 0.35f, kTube = 0.15f;

// Even and at least 6, with segments^2 triangles per torus closest to the share asked for.
int torus_segments(std::size_t triangles) {
  const double share = static_cast<double>(triangles - 2) / static_cast<double>(kGeneratedTori);
  return std::max(6, 2 * static_cast<int>(std::lround(std::sqrt(share) / 2.0)));
}

}  // namespace

Scene make_generated_scene(std::size_t triangles) {
  const int segments = torus_segments(std::max(triangles, kMinGeneratedTriangles));
  const Mesh torus = make_torus(kRadius, kTube, segments, segments / 2);
  Mesh tori{"tori", {}, {}, {}, glm::vec3(0.75f)};
  const float first = -0.5f * kSpacing * (kGrid - 1);
  for (int row = 0; row < kGrid; ++row)
    for (int column = 0; column < kGrid; ++column) {
      const bool standing = (row + column) % 2 == 1;
      const glm::vec3 centre(first + kSpacing * column, standing ? kRadius + kTube : kTube, first + kSpacing * row);
      const glm::vec3 turn(standing ? 90.0f : 0.0f, 30.0f * static_cast<float>(row * kGrid + column), 0.0f);
      append(tori, torus, placement(centre, turn));
    }
  const float floor_size = kSpacing * (kGrid + 1);
  return {"generated-" + std::to_string(triangles),
          {placed("floor", glm::vec3(0.8f), make_plane({floor_size, floor_size})), std::move(tori)},
          {},
          {}};
}

}  // namespace aolab
