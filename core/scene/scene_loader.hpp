// What a config's `scene:` names: a built-in scene, a scene file (.yaml, .yml), a glTF file (.gltf,
// .glb) or an OBJ file (.obj); files are told apart from names by their extension.
#pragma once

#include "scene/scene_definition.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aolab {

enum class SceneFileKind { SceneYaml, Gltf, Obj };

std::optional<SceneFileKind> scene_file_kind(const std::filesystem::path& path);  // by extension, any case

// A built-in name or a file path. Throws SceneError or ConfigError for a bad file,
// std::invalid_argument for a name that is neither.
SceneDefinition scene_definition(const std::string& scene);
Scene load_scene(const std::string& scene);

// The views of a built-in scene or a scene file; none for model files and unknown names.
std::vector<Viewpoint> scene_views(const std::string& scene);

// The meshes of a glTF or OBJ file.
std::vector<Mesh> load_model_file(const std::filesystem::path& file);

}  // namespace aolab
