// Wavefront OBJ files through tinyobjloader.
#pragma once

#include "scene/scene.hpp"

#include <filesystem>
#include <vector>

namespace aolab {

// One mesh per object and material, the material's diffuse colour as albedo; polygons are
// triangulated, and normals computed (smooth) where the file gives none. Throws SceneError naming
// the file and what is wrong.
std::vector<Mesh> load_obj(const std::filesystem::path& file);

}  // namespace aolab
