#include "scene/builtin_scenes.hpp"

#include <functional>
#include <stdexcept>
#include <utility>

namespace aolab {

namespace {

const glm::vec3 kFloor{0.75f, 0.75f, 0.72f};

// Contact occlusion everywhere: boxes and spheres resting on the floor, one box against another,
// a sphere against a box, a box stacked on a box.
Scene contact_scene() {
  Scene scene{"default", {}};
  scene.meshes.push_back(make_plane("floor", {0, 0, 0}, {40, 40}, kFloor));
  scene.meshes.push_back(make_box("box_large", {-1.2f, 0.75f, 0}, {1.5f, 1.5f, 1.5f}, {0.85f, 0.35f, 0.3f}));
  scene.meshes.push_back(make_box("box_side", {0.2f, 0.4f, 0.3f}, {1.3f, 0.8f, 0.8f}, {0.3f, 0.5f, 0.85f}));
  scene.meshes.push_back(make_box("box_top", {-1.2f, 1.75f, 0}, {0.8f, 0.5f, 0.8f}, {0.9f, 0.8f, 0.3f}));
  scene.meshes.push_back(make_sphere("sphere", {1.6f, 0.7f, 0.4f}, 0.7f, {0.4f, 0.8f, 0.45f}));
  scene.meshes.push_back(make_sphere("sphere_small", {0.3f, 0.35f, 1.6f}, 0.35f, {0.8f, 0.8f, 0.85f}));
  return scene;
}

// One large floor: nothing occludes anything.
Scene plane_scene() {
  Scene scene{"plane", {}};
  scene.meshes.push_back(make_plane("floor", {0, 0, 0}, {200, 200}, kFloor));
  return scene;
}

// A unit cube on the floor: one contact crease around its base.
Scene box_scene() {
  Scene scene{"box", {}};
  scene.meshes.push_back(make_plane("floor", {0, 0, 0}, {200, 200}, kFloor));
  scene.meshes.push_back(make_box("box", {0, 0.5f, 0}, {1, 1, 1}, {0.8f, 0.4f, 0.3f}));
  return scene;
}

const std::vector<std::pair<std::string, std::function<Scene()>>>& registry() {
  static const std::vector<std::pair<std::string, std::function<Scene()>>> scenes{
      {"default", contact_scene}, {"plane", plane_scene}, {"box", box_scene}};
  return scenes;
}

}  // namespace

std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  for (const auto& [name, make] : registry()) names.push_back(name);
  return names;
}

Scene builtin_scene(std::string_view name) {
  for (const auto& [candidate, make] : registry())
    if (candidate == name) return make();
  throw std::invalid_argument("unknown scene '" + std::string(name) + "'");
}

}  // namespace aolab
