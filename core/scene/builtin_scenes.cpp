#include "scene/builtin_scenes.hpp"

#include "scene/study_scenes.hpp"
#include "scene/test_scenes.hpp"

#include <stdexcept>

namespace aolab {

const std::vector<SceneDefinition>& builtin_scenes() {
  static const std::vector<SceneDefinition> scenes{
      contact_scene(), plane_scene(), box_scene(),    corner_scene(),  sphere_on_plane_scene(), thin_scene(),
      poles_scene(),   steps_scene(), edge_scene(),   forge_scene(),   creature_scene(),        village_scene(),
      bunny_scene()};
  return scenes;
}

std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  for (const SceneDefinition& scene : builtin_scenes()) names.push_back(scene.name);
  return names;
}

const SceneDefinition* find_builtin_scene(std::string_view name) {
  for (const SceneDefinition& scene : builtin_scenes())
    if (scene.name == name) return &scene;
  return nullptr;
}

Scene builtin_scene(std::string_view name) {
  if (const SceneDefinition* scene = find_builtin_scene(name)) return scene->build();
  throw std::invalid_argument("unknown scene '" + std::string(name) + "'");
}

}  // namespace aolab
