// The face indices of an OBJ file, checked line by line before tinyobjloader reads it: the loader
// neither names the line of a bad index nor refuses one that points outside the vertex list.
#pragma once

#include <filesystem>

namespace aolab {

// Throws SceneError naming the file and line of the first face corner whose vertex, texture
// coordinate or normal index is not in the file: 0, beyond the list (positive indices count from
// the start of the whole file), before its start (negative ones count back from the line), or
// not an integer at all.
void check_obj_face_indices(const std::filesystem::path& file);

}  // namespace aolab
