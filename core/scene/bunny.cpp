// The Stanford bunny, as Debian's glmark2-data ships it, resting on a floor.
#include "scene/mesh_ops.hpp"
#include "scene/obj_loader.hpp"
#include "scene/primitives.hpp"
#include "scene/scene_error.hpp"
#include "scene/study_scenes.hpp"

namespace aolab {
namespace {

std::vector<Mesh> bunny_geometry() {
  std::error_code error;
  if (!std::filesystem::is_regular_file(kBunnyObj, error))
    throw SceneError(kBunnyObj, "scene 'bunny' needs the Stanford bunny from Debian's glmark2-data; install it with "
                                "scripts/install-deps.sh or apt-get install glmark2-data");
  Mesh bunny{"bunny", {}, {}, {}, {0.82f, 0.78f, 0.72f}};
  for (const Mesh& part : load_obj(kBunnyObj)) append(bunny, part);
  const float lowest = mesh_bounds(bunny).min.y;
  return {placed("floor", {0.6f, 0.6f, 0.62f}, make_plane({20, 20})), placed("bunny", bunny.albedo, bunny, placement({0, -lowest, 0}))};
}

const Pose kProfile{{0, 1.3f, 4.5f}, {0, 0.85f, 0}, 45};
const Pose kFace{{-3.6f, 1.6f, 2.2f}, {0, 0.8f, 0}, 45};

}  // namespace

SceneDefinition bunny_scene() {
  return {"bunny",
          "the Stanford bunny (scanned, from Debian's glmark2-data) on a floor",
          {{"profile", kProfile}, {"face", kFace}},
          {{"orbit", 120, OrbitPath{{0, 0.8f, 0}, 4.5f, 1.0f, 0, 360, 45}}},
          bunny_geometry};
}

}  // namespace aolab
