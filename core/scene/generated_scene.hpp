// A test scene of a chosen size, for measuring how the renderer and the reference grow with
// triangles: an 8 x 8 field of tori on a floor, every other one standing, so that every size has the
// same contact creases, holes and gaps to occlude.
#pragma once

#include "scene/scene.hpp"

#include <cstddef>

namespace aolab {

inline constexpr std::size_t kGeneratedTori = 64;
// The fewest triangles a generated scene can have: every torus 6 segments by 3 sides, and the floor.
inline constexpr std::size_t kMinGeneratedTriangles = kGeneratedTori * 36 + 2;

// Close to `triangles` (at least kMinGeneratedTriangles): each torus has s segments by s / 2 sides,
// s even, so the scene has 64 s^2 + 2 triangles. The same count gives the same scene.
Scene make_generated_scene(std::size_t triangles);

}  // namespace aolab
