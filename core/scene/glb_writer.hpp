// Exporting a scene as one binary glTF 2.0 file (.glb), through tinygltf's writer.
#pragma once

#include "scene/scene.hpp"

#include <filesystem>

namespace aolab {

// One node per mesh, its world-space positions, normals and 32-bit indices in one buffer, its
// albedo as a non-metallic base colour. Throws SceneError when the file cannot be written.
void write_glb(const Scene& scene, const std::filesystem::path& file);

}  // namespace aolab
