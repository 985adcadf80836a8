// Reading a glTF accessor's elements, with every offset and length checked against the buffer
// view and buffer it reads, so that a bad file is an error and never a read out of bounds.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace aolab {

// A file whose data does not make sense; the glTF loader adds the file name.
struct GltfDataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// VEC3 of FLOAT, as positions and normals are.
std::vector<glm::vec3> read_vec3_accessor(const tinygltf::Model& model, int accessor);
// SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, as indices are.
std::vector<std::uint32_t> read_index_accessor(const tinygltf::Model& model, int accessor);

}  // namespace aolab
