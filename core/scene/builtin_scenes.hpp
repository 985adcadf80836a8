// Scenes generated at load time, by name.
#pragma once

#include "scene/scene.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace aolab {

std::vector<std::string> builtin_scene_names();
// Throws std::invalid_argument for an unknown name.
Scene builtin_scene(std::string_view name);

}  // namespace aolab
