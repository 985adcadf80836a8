// The study's scenes: three built from procedural geometry, with triangle counts near the study's
// Table 1 so timings compare, and one scanned mesh. docs/scenes.md describes each.
#pragma once

#include "scene/scene_definition.hpp"

#include <filesystem>

namespace aolab {

SceneDefinition forge_scene();     // a blacksmith's workshop, about 10k triangles
SceneDefinition creature_scene();  // an armoured animal, about 16k triangles
SceneDefinition village_scene();   // six two-storey houses, about 26k triangles
SceneDefinition bunny_scene();     // the Stanford bunny from Debian's glmark2-data, about 70k triangles

// Where Debian's glmark2-data installs the bunny.
inline const std::filesystem::path kBunnyObj = "/usr/share/glmark2/models/bunny.obj";

}  // namespace aolab
