#include "scene/obj_loader.hpp"

#include "scene/mesh_ops.hpp"
#include "scene/obj_face_check.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_notes.hpp"

#include <tiny_obj_loader.h>

#include <map>
#include <utility>

namespace aolab {
namespace {

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

tinyobj::ObjReader parse(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) throw SceneError(file, "cannot read file");
  check_obj_face_indices(file);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = file.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config)) throw SceneError(file, first_line(reader.Error()));
  if (!reader.Warning().empty()) note_ignored(file, first_line(reader.Warning()));
  return reader;
}

constexpr int kNoNormal = -1;  // tinyobjloader's index of a corner that names no normal

// One shape's faces of one material, its vertices shared where the file shares them.
class MeshAssembler {
 public:
  MeshAssembler(const std::filesystem::path& file, const tinyobj::attrib_t& attrib, std::string name, glm::vec3 albedo)
      : file_(file), attrib_(attrib), mesh_{std::move(name), {}, {}, {}, albedo} {}

  void add_corner(const tinyobj::index_t& corner) {
    check(corner.vertex_index, attrib_.vertices.size(), "vertex");
    if (corner.normal_index != kNoNormal) check(corner.normal_index, attrib_.normals.size(), "normal");
    const auto key = std::make_pair(corner.vertex_index, corner.normal_index);
    auto [slot, added] = shared_.try_emplace(key, static_cast<std::uint32_t>(mesh_.positions.size()));
    if (added) {
      mesh_.positions.push_back(read(attrib_.vertices, corner.vertex_index));
      mesh_.normals.push_back(corner.normal_index != kNoNormal ? read(attrib_.normals, corner.normal_index) : glm::vec3(0));
      if (corner.normal_index == kNoNormal) without_normals_ = true;
    }
    mesh_.indices.push_back(slot->second);
  }

  Mesh finish() && {
    if (without_normals_) compute_normals(mesh_);
    return std::move(mesh_);
  }

 private:
  void check(int index, std::size_t floats, const char* what) const {
    const auto count = static_cast<long long>(floats / 3);
    if (index < 0 || index >= count)
      throw SceneError(file_, "face refers to " + std::string(what) + " " + std::to_string(index + 1) + ", but the file has " +
                                  std::to_string(count));
  }
  static glm::vec3 read(const std::vector<tinyobj::real_t>& floats, int index) {
    const auto at = static_cast<std::size_t>(index) * 3;
    return {floats[at], floats[at + 1], floats[at + 2]};
  }

  const std::filesystem::path& file_;
  const tinyobj::attrib_t& attrib_;
  Mesh mesh_;
  std::map<std::pair<int, int>, std::uint32_t> shared_;
  bool without_normals_ = false;
};

const tinyobj::material_t* find_material(const tinyobj::ObjReader& reader, int id) {
  const std::vector<tinyobj::material_t>& materials = reader.GetMaterials();
  return id >= 0 && static_cast<std::size_t>(id) < materials.size() ? &materials[static_cast<std::size_t>(id)] : nullptr;
}

void add_shape(const std::filesystem::path& file, const tinyobj::ObjReader& reader, const tinyobj::shape_t& shape,
               std::vector<Mesh>& meshes) {
  if (!shape.lines.indices.empty() || !shape.points.indices.empty()) note_ignored(file, "lines and points are ignored");
  const std::string name = shape.name.empty() ? file.stem().string() : shape.name;
  std::map<int, MeshAssembler> by_material;
  for (std::size_t face = 0; face < shape.mesh.num_face_vertices.size(); ++face) {
    if (shape.mesh.num_face_vertices[face] != 3)
      throw SceneError(file, "face " + std::to_string(face + 1) + " of '" + name + "' could not be triangulated");
    const int id = shape.mesh.material_ids[face];
    auto slot = by_material.find(id);
    if (slot == by_material.end()) {
      const tinyobj::material_t* material = find_material(reader, id);
      const glm::vec3 albedo = material ? glm::vec3(material->diffuse[0], material->diffuse[1], material->diffuse[2]) : glm::vec3(0.8f);
      slot = by_material.try_emplace(id, file, reader.GetAttrib(), material ? name + "/" + material->name : name, albedo).first;
    }
    for (std::size_t corner = 0; corner < 3; ++corner) slot->second.add_corner(shape.mesh.indices[face * 3 + corner]);
  }
  for (auto& [id, assembler] : by_material) meshes.push_back(std::move(assembler).finish());
}

}  // namespace

std::vector<Mesh> load_obj(const std::filesystem::path& file) {
  const tinyobj::ObjReader reader = parse(file);
  std::vector<Mesh> meshes;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) add_shape(file, reader, shape, meshes);
  return meshes;
}

}  // namespace aolab
