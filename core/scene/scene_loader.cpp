#include "scene/scene_loader.hpp"

#include "scene/builtin_scenes.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/obj_loader.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_file.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace aolab {

std::optional<SceneFileKind> scene_file_kind(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".yaml" || extension == ".yml") return SceneFileKind::SceneYaml;
  if (extension == ".gltf" || extension == ".glb") return SceneFileKind::Gltf;
  if (extension == ".obj") return SceneFileKind::Obj;
  return std::nullopt;
}

std::vector<Mesh> load_model_file(const std::filesystem::path& file) {
  return scene_file_kind(file) == SceneFileKind::Obj ? load_obj(file) : load_gltf(file);
}

SceneDefinition scene_definition(const std::string& scene) {
  if (const SceneDefinition* builtin = find_builtin_scene(scene)) return *builtin;
  const std::optional<SceneFileKind> kind = scene_file_kind(scene);
  if (!kind) throw std::invalid_argument("unknown scene '" + scene + "'");
  if (*kind == SceneFileKind::SceneYaml) return read_scene_file(scene);
  const std::filesystem::path file = scene;
  return {file.stem().string(), "model file " + scene, {}, {}, [file] { return load_model_file(file); }};
}

Scene load_scene(const std::string& scene) {
  Scene built = scene_definition(scene).build();
  if (built.triangle_count() == 0) throw SceneError(scene, "the scene has no triangles to render");
  return built;
}

std::vector<Viewpoint> scene_views(const std::string& scene) {
  if (const SceneDefinition* builtin = find_builtin_scene(scene)) return builtin->views;
  if (scene_file_kind(scene) == SceneFileKind::SceneYaml) return read_scene_file(scene).views;
  return {};
}

}  // namespace aolab
