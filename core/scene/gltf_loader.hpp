// glTF 2.0 files (.gltf with its buffers and images, or .glb) through tinygltf.
#pragma once

#include "scene/scene.hpp"

#include <filesystem>
#include <vector>

namespace aolab {

// The triangle meshes of the file's default scene in world space: every node's meshes moved by the
// node's whole chain of parent transforms, one mesh per primitive. Flat normals where a primitive
// has none (as glTF asks); albedo is the base colour factor times the mean of the base colour
// texture. Whatever else the file holds is left out with a note. Throws SceneError naming the file
// and what is wrong.
std::vector<Mesh> load_gltf(const std::filesystem::path& file);

}  // namespace aolab
