#include "scene/gltf_loader.hpp"

#include "io/input_path.hpp"
#include "scene/gltf_accessor.hpp"
#include "scene/mesh_ops.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_notes.hpp"

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace aolab {
namespace {

namespace fs = std::filesystem;

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// tinygltf's file access, made to refuse what is not a regular file: its own opens the file to see
// whether it exists and reads it whole, and both block forever on a FIFO a buffer URI names.
bool file_exists(const std::string& file, void* /*user_data*/) {
  std::error_code error;
  return fs::exists(file, error);
}

bool read_regular_file(std::vector<unsigned char>* bytes, std::string* problem, const std::string& file, void* user_data) {
  if (const std::optional<std::string> why = input_file_problem(file)) {
    if (problem) *problem += "buffer file " + *why;
    return false;
  }
  return tinygltf::ReadWholeFile(bytes, problem, file, user_data);
}

tinygltf::Model read_model(const fs::path& file) {
  std::error_code error;
  if (!fs::is_regular_file(file, error)) throw SceneError(file, "cannot read file");
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&file_exists, &tinygltf::ExpandFilePath, &read_regular_file, &tinygltf::WriteWholeFile, nullptr});
  tinygltf::Model model;
  std::string problem, warning;
  const bool binary = file.extension() == ".glb";
  const bool read = binary ? loader.LoadBinaryFromFile(&model, &problem, &warning, file.string())
                           : loader.LoadASCIIFromFile(&model, &problem, &warning, file.string());
  if (!read) throw SceneError(file, "cannot read glTF: " + first_line(problem));
  if (!warning.empty()) note_ignored(file, first_line(warning));
  return model;
}

glm::mat4 local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 matrix;
    for (int i = 0; i < 16; ++i) glm::value_ptr(matrix)[i] = static_cast<float>(node.matrix[static_cast<std::size_t>(i)]);
    return matrix;
  }
  glm::mat4 transform(1);
  if (node.translation.size() == 3)
    transform = glm::translate(transform, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)
    transform *= glm::mat4_cast(glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                                          static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2])));
  if (node.scale.size() == 3) transform = glm::scale(transform, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
  return transform;
}

std::string mode_name(int mode) {
  static constexpr std::array<const char*, 7> kModes{"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                                     "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return mode >= 0 && mode < 7 ? kModes[static_cast<std::size_t>(mode)] : std::to_string(mode);
}

template <class T>
const T& element(const std::vector<T>& list, int index, const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= list.size())
    throw GltfDataError(what + " " + std::to_string(index) + " does not exist (the file has " + std::to_string(list.size()) + ")");
  return list[static_cast<std::size_t>(index)];
}

float srgb_to_linear(float value) {
  return value <= 0.04045f ? value / 12.92f : std::pow((value + 0.055f) / 1.055f, 2.4f);
}

class GltfReader {
 public:
  GltfReader(const fs::path& file, const tinygltf::Model& model) : file_(file), model_(model) {}

  std::vector<Mesh> read() && {
    note_unused_parts();
    for (int node : root_nodes()) visit(node, glm::mat4(1));
    return std::move(meshes_);
  }

 private:
  void note_unused_parts() const {
    if (!model_.animations.empty()) note_ignored(file_, "animations are ignored");
    if (!model_.lights.empty()) note_ignored(file_, "lights are ignored");
    if (!model_.extensionsUsed.empty()) note_ignored(file_, "extensions are ignored (" + model_.extensionsUsed.front() + "...)");
  }

  std::vector<int> root_nodes() const {
    if (model_.scenes.empty()) {  // no scene: every node that is nobody's child
      std::vector<bool> child(model_.nodes.size(), false);
      for (const tinygltf::Node& node : model_.nodes)
        for (int index : node.children)
          if (index >= 0 && static_cast<std::size_t>(index) < child.size()) child[static_cast<std::size_t>(index)] = true;
      std::vector<int> roots;
      for (std::size_t i = 0; i < child.size(); ++i)
        if (!child[i]) roots.push_back(static_cast<int>(i));
      return roots;
    }
    const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
    if (model_.scenes.size() > 1) note_ignored(file_, "only scene " + std::to_string(scene) + " is loaded");
    return element(model_.scenes, scene, "scene").nodes;
  }

  void visit(int index, const glm::mat4& parent) {
    const tinygltf::Node& node = element(model_.nodes, index, "node");
    if (std::find(path_.begin(), path_.end(), index) != path_.end())
      throw GltfDataError("node " + std::to_string(index) + " is its own ancestor");
    path_.push_back(index);
    const glm::mat4 world = parent * local_transform(node);
    if (node.camera >= 0) note_ignored(file_, "cameras are ignored");
    if (node.skin >= 0) note_ignored(file_, "skins are ignored: skinned meshes stay in their bind pose");
    if (node.mesh >= 0) {
      const tinygltf::Mesh& mesh = element(model_.meshes, node.mesh, "mesh");
      for (std::size_t i = 0; i < mesh.primitives.size(); ++i) meshes_.push_back(placed_primitive(mesh, i, world));
    }
    for (int child : node.children) visit(child, world);
    path_.pop_back();
  }

  Mesh placed_primitive(const tinygltf::Mesh& mesh, std::size_t index, const glm::mat4& world) const {
    const tinygltf::Primitive& primitive = mesh.primitives[index];
    const std::string mesh_name = mesh.name.empty() ? "mesh" : mesh.name;
    const std::string name = mesh.primitives.size() > 1 ? mesh_name + "/" + std::to_string(index) : mesh_name;
    const std::string where = "mesh '" + mesh_name + "' primitive " + std::to_string(index);
    if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES)
      throw GltfDataError(where + " has mode " + mode_name(primitive.mode) + "; aolab reads only TRIANGLES");
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) throw GltfDataError(where + " has no POSITION attribute");
    Mesh shape{name, read_vec3_accessor(model_, position->second), {}, {}, albedo(primitive.material)};
    shape.indices = indices(primitive, shape.positions.size(), where);
    read_normals(primitive, shape, where);
    if (!primitive.targets.empty()) note_ignored(file_, "morph targets are ignored");
    return placed(name, shape.albedo, shape, world);
  }

  std::vector<std::uint32_t> indices(const tinygltf::Primitive& primitive, std::size_t vertices, const std::string& where) const {
    std::vector<std::uint32_t> result;
    if (primitive.indices >= 0) {
      result = read_index_accessor(model_, primitive.indices);
    } else {
      result.resize(vertices);
      std::iota(result.begin(), result.end(), 0u);
    }
    if (result.size() % 3 != 0)
      throw GltfDataError(where + " has " + std::to_string(result.size()) + " vertex indices, not whole triangles");
    for (std::uint32_t index : result)
      if (index >= vertices)
        throw GltfDataError(where + ": index " + std::to_string(index) + " is out of range (the primitive has " +
                            std::to_string(vertices) + " vertices)");
    return result;
  }

  void read_normals(const tinygltf::Primitive& primitive, Mesh& shape, const std::string& where) const {
    const auto normal = primitive.attributes.find("NORMAL");
    if (normal == primitive.attributes.end()) return compute_flat_normals(shape);
    shape.normals = read_vec3_accessor(model_, normal->second);
    if (shape.normals.size() != shape.positions.size())
      throw GltfDataError(where + " has " + std::to_string(shape.normals.size()) + " normals for " +
                          std::to_string(shape.positions.size()) + " positions");
  }

  glm::vec3 albedo(int index) const {
    if (index < 0) return Mesh{}.albedo;
    const tinygltf::Material& material = element(model_.materials, index, "material");
    const std::vector<double>& factor = material.pbrMetallicRoughness.baseColorFactor;
    glm::vec3 colour = factor.size() >= 3 ? glm::vec3(factor[0], factor[1], factor[2]) : glm::vec3(1);
    if (material.pbrMetallicRoughness.baseColorTexture.index >= 0)
      colour *= texture_mean(material.pbrMetallicRoughness.baseColorTexture.index);
    if (material.normalTexture.index >= 0 || material.occlusionTexture.index >= 0 || material.emissiveTexture.index >= 0 ||
        material.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0)
      note_ignored(file_, "textures other than base colour are ignored");
    return colour;
  }

  // The texture's mean colour, linear: one albedo per mesh is all a G-buffer for AO needs.
  glm::vec3 texture_mean(int index) const {
    const tinygltf::Texture& texture = element(model_.textures, index, "texture");
    const tinygltf::Image& image = element(model_.images, texture.source, "image");
    if (image.image.empty() || image.bits != 8 || image.component < 3) {
      note_ignored(file_, "image " + std::to_string(texture.source) + " could not be read; its material's factor alone is used");
      return glm::vec3(1);
    }
    note_ignored(file_, "base colour textures are averaged: one albedo per mesh");
    glm::dvec3 sum(0);
    const auto stride = static_cast<std::size_t>(image.component);
    const std::size_t pixels = image.image.size() / stride;
    for (std::size_t i = 0; i < pixels; ++i)
      for (int c = 0; c < 3; ++c) sum[c] += srgb_to_linear(image.image[i * stride + static_cast<std::size_t>(c)] / 255.0f);
    return glm::vec3(sum / static_cast<double>(pixels));
  }

  const fs::path& file_;
  const tinygltf::Model& model_;
  std::vector<int> path_;  // the nodes from the root to the one being visited
  std::vector<Mesh> meshes_;
};

}  // namespace

std::vector<Mesh> load_gltf(const fs::path& file) {
  const tinygltf::Model model = read_model(file);
  try {
    return GltfReader(file, model).read();
  } catch (const GltfDataError& error) {
    throw SceneError(file, error.what());
  }
}

}  // namespace aolab
