#include "scene/gltf_accessor.hpp"

#include <tiny_gltf.h>

#include <cstring>
#include <initializer_list>
#include <span>

namespace aolab {
namespace {

std::string accessor_name(int index) { return "accessor " + std::to_string(index); }

const tinygltf::Accessor& find_accessor(const tinygltf::Model& model, int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    throw GltfDataError(accessor_name(index) + " does not exist (the file has " + std::to_string(model.accessors.size()) + ")");
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  if (accessor.sparse.isSparse) throw GltfDataError(accessor_name(index) + " is sparse, which aolab does not read");
  return accessor;
}

void check_layout(const tinygltf::Accessor& accessor, int index, int type, std::initializer_list<int> component_types,
                  const char* expected) {
  for (int component_type : component_types)
    if (accessor.type == type && accessor.componentType == component_type) return;
  throw GltfDataError(accessor_name(index) + " must hold " + expected);
}

// The bytes of each element, `element_size` long and `stride` apart, all inside the buffer.
struct Elements {
  const unsigned char* first;
  std::size_t stride;
  std::size_t count;
};

Elements locate(const tinygltf::Model& model, const tinygltf::Accessor& accessor, int index) {
  const std::string name = accessor_name(index);
  if (accessor.bufferView < 0 || static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size())
    throw GltfDataError(name + " has no buffer view");
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  const std::string view_name = "buffer view " + std::to_string(accessor.bufferView);
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    throw GltfDataError(view_name + " refers to buffer " + std::to_string(view.buffer) + ", which does not exist");
  const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
  if (view.byteLength > buffer.data.size() || view.byteOffset > buffer.data.size() - view.byteLength)
    throw GltfDataError(view_name + " runs past the end of buffer " + std::to_string(view.buffer) + " (" +
                        std::to_string(buffer.data.size()) + " bytes)");
  const int stride = accessor.ByteStride(view);
  const auto element_size = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType)) *
                                                     tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type)));
  if (stride <= 0) throw GltfDataError(view_name + " has an invalid byte stride for " + name);
  // Bounding count and offset by the view's length first keeps the end's arithmetic from wrapping.
  const bool inside = accessor.count <= view.byteLength && accessor.byteOffset <= view.byteLength &&
                      (accessor.count == 0 || accessor.byteOffset + (accessor.count - 1) * static_cast<std::size_t>(stride) +
                                                      element_size <= view.byteLength);
  if (!inside) throw GltfDataError(name + " reads past the end of " + view_name);
  return {buffer.data.data() + view.byteOffset + accessor.byteOffset, static_cast<std::size_t>(stride), accessor.count};
}

template <class T>
T read_element(const Elements& elements, std::size_t i) {
  T value;
  std::memcpy(&value, elements.first + i * elements.stride, sizeof value);
  return value;
}

}  // namespace

std::vector<glm::vec3> read_vec3_accessor(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = find_accessor(model, index);
  check_layout(accessor, index, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "VEC3 of FLOAT");
  const Elements elements = locate(model, accessor, index);
  std::vector<glm::vec3> values(elements.count);
  for (std::size_t i = 0; i < elements.count; ++i) values[i] = read_element<glm::vec3>(elements, i);
  return values;
}

std::vector<std::uint32_t> read_index_accessor(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = find_accessor(model, index);
  check_layout(accessor, index, TINYGLTF_TYPE_SCALAR,
               {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
               "SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  const Elements elements = locate(model, accessor, index);
  std::vector<std::uint32_t> values(elements.count);
  for (std::size_t i = 0; i < elements.count; ++i) {
    switch (accessor.componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: values[i] = read_element<std::uint8_t>(elements, i); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: values[i] = read_element<std::uint16_t>(elements, i); break;
      default: values[i] = read_element<std::uint32_t>(elements, i); break;
    }
  }
  return values;
}

}  // namespace aolab
