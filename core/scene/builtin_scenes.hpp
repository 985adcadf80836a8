// The scenes built into aolab, generated at load time, by name.
#pragma once

#include "scene/scene.hpp"
#include "scene/scene_definition.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace aolab {

std::vector<std::string> builtin_scene_names();
const std::vector<SceneDefinition>& builtin_scenes();
const SceneDefinition* find_builtin_scene(std::string_view name);  // nullptr for an unknown name
// Throws std::invalid_argument for an unknown name.
Scene builtin_scene(std::string_view name);

}  // namespace aolab
