// A scene as a catalogue knows it: its name, views and paths at once, its geometry when asked,
// so that a config can be checked against the views without building or reading any mesh.
#pragma once

#include "scene/scene.hpp"

#include <functional>
#include <string>
#include <vector>

namespace aolab {

struct SceneDefinition {
  std::string name;
  std::string summary;  // one line, for `aolab scenes`
  std::vector<Viewpoint> views;
  std::vector<CameraPath> paths;
  std::function<std::vector<Mesh>()> geometry;

  Scene build() const { return {name, geometry(), views, paths}; }
};

}  // namespace aolab
