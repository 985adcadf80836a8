// A scene as a run holds it: the meshes, and a hash of what their draws read, taken once when the
// scene is loaded. Renderers compare the hashes to tell their scenes apart (shared passes), so a
// rebuild on the same scene (a case, an evaluation, an edit) never hashes it again.
#pragma once

#include "scene/scene.hpp"

#include <string>

namespace aolab {

struct LoadedScene {
  explicit LoadedScene(Scene loaded);  // hashes it

  Scene scene;
  std::string content_hash;
};

}  // namespace aolab
