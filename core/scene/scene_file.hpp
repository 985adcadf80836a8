// Scene files: YAML listing instances of primitives and of glTF or OBJ files, with named views and
// camera paths. docs/scenes.md describes the format.
#pragma once

#include "scene/scene_definition.hpp"

#include <filesystem>

namespace aolab {

// Reads and checks the whole file, primitives included; the model files it instances are read
// when the geometry is built. Paths in the file are relative to the file's folder. Throws
// ConfigError located at the problem in the file.
SceneDefinition read_scene_file(const std::filesystem::path& file);

}  // namespace aolab
