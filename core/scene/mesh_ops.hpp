// Building scenes out of meshes: placing a shape, merging shapes that share an albedo, and the
// normals and bounds of what was built.
#pragma once

#include "scene/scene.hpp"

#include <glm/mat4x4.hpp>

#include <string>

namespace aolab {

// Scale, then rotate about x, then y, then z (degrees), then translate.
glm::mat4 placement(glm::vec3 translate, glm::vec3 rotate_deg = glm::vec3(0), glm::vec3 scale = glm::vec3(1));

// Appends `part` moved by `transform`; a mirroring transform keeps the triangles' winding
// counter-clockwise. Albedo and name stay those of `into`.
void append(Mesh& into, const Mesh& part, const glm::mat4& transform = glm::mat4(1));

// A mesh named `name` of one albedo holding `shape` moved by `transform`.
Mesh placed(std::string name, glm::vec3 albedo, const Mesh& shape, const glm::mat4& transform = glm::mat4(1));

// Replaces the normals by area-weighted averages of the faces around each vertex.
void compute_normals(Mesh& mesh);
// Gives every triangle its own three vertices, each with the triangle's normal.
void compute_flat_normals(Mesh& mesh);

Bounds mesh_bounds(const Mesh& mesh);

}  // namespace aolab
