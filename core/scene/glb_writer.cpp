#include "scene/glb_writer.hpp"

#include "io/output_path.hpp"
#include "io/text_escape.hpp"
#include "scene/mesh_ops.hpp"
#include "scene/scene_error.hpp"

#include <tiny_gltf.h>

#include <cstring>
#include <sstream>

namespace aolab {
namespace {

// Appends `values` to the model's one buffer as a new view; returns the view's index.
template <class T>
int add_view(tinygltf::Model& model, const std::vector<T>& values, int target) {
  std::vector<unsigned char>& data = model.buffers.front().data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = values.size() * sizeof(T);
  view.target = target;
  data.resize(data.size() + view.byteLength);
  std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& model, int view, int type, int component_type, std::size_t count) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.type = type;
  accessor.componentType = component_type;
  accessor.count = count;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

int add_material(tinygltf::Model& model, const Mesh& mesh) {
  tinygltf::Material material;
  material.name = valid_utf8(mesh.name);
  material.pbrMetallicRoughness.baseColorFactor = {mesh.albedo.r, mesh.albedo.g, mesh.albedo.b, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  model.materials.push_back(material);
  return static_cast<int>(model.materials.size() - 1);
}

void add_mesh(tinygltf::Model& model, const Mesh& mesh) {
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  const int positions = add_accessor(model, add_view(model, mesh.positions, TINYGLTF_TARGET_ARRAY_BUFFER),
                                     TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, mesh.positions.size());
  const Bounds bounds = mesh_bounds(mesh);  // glTF requires a position accessor's bounds
  model.accessors[static_cast<std::size_t>(positions)].minValues = {bounds.min.x, bounds.min.y, bounds.min.z};
  model.accessors[static_cast<std::size_t>(positions)].maxValues = {bounds.max.x, bounds.max.y, bounds.max.z};
  primitive.attributes["POSITION"] = positions;
  primitive.attributes["NORMAL"] = add_accessor(model, add_view(model, mesh.normals, TINYGLTF_TARGET_ARRAY_BUFFER),
                                                TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, mesh.normals.size());
  primitive.indices = add_accessor(model, add_view(model, mesh.indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                   TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, mesh.indices.size());
  primitive.material = add_material(model, mesh);

  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = valid_utf8(mesh.name);
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  tinygltf::Node node;
  node.name = valid_utf8(mesh.name);
  node.mesh = static_cast<int>(model.meshes.size() - 1);
  model.nodes.push_back(node);
  model.scenes.front().nodes.push_back(static_cast<int>(model.nodes.size() - 1));
}

}  // namespace

void write_glb(const Scene& scene, const std::filesystem::path& file) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "aolab";
  model.buffers.emplace_back();
  model.scenes.emplace_back();
  model.scenes.front().name = valid_utf8(scene.name);
  model.defaultScene = 0;
  for (const Mesh& mesh : scene.meshes)
    if (!mesh.indices.empty()) add_mesh(model, mesh);
  // Into memory first: tinygltf's own file writing reports success whether or not the file was written.
  std::ostringstream bytes;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, bytes, false, true)) throw SceneError(file, "cannot encode the scene as glTF");
  write_whole_file(file, bytes.view());
}

}  // namespace aolab
