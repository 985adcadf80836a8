// The primitive shapes, in their own space: centred on the origin, y up, metres. Flat faces are
// flat-shaded; round surfaces are smooth.
#pragma once

#include "scene/scene.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace aolab {

Mesh make_plane(glm::vec2 size);  // size.x along x, size.y along z, facing +y; 2 triangles
Mesh make_box(glm::vec3 size);    // 12 triangles
// `rings` from pole to pole, twice as many segments around: 2 * rings * (2 * rings - 2) triangles.
Mesh make_sphere(float radius, int rings = 24);
// Axis along y, capped: 4 * segments triangles.
Mesh make_cylinder(float radius, float height, int segments = 32);
// Base centred on the origin, apex `height` up the y axis: 2 * segments triangles.
Mesh make_cone(float radius, float height, int segments = 16);
// A gable roof: a triangle of base size.z and height size.y in the yz plane, ridge along x at the
// top, extruded over size.x; 8 triangles.
Mesh make_prism(glm::vec3 size);
// In the xz plane: `radius` to the middle of the tube; 2 * segments * sides triangles.
Mesh make_torus(float radius, float tube_radius, int segments = 48, int sides = 16);

// Appends a box of `size` centred on `center`, rotated as placement() rotates.
void add_box(Mesh& into, glm::vec3 center, glm::vec3 size, glm::vec3 rotate_deg = glm::vec3(0));

}  // namespace aolab
