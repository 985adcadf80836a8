// The scenes whose geometry is simple enough to reason about exactly.
#include "scene/mesh_ops.hpp"
#include "scene/primitives.hpp"
#include "scene/test_scenes.hpp"

namespace aolab {
namespace {

// A floor much larger than any AO radius, so its edges are never in reach.
Mesh large_floor() { return placed("floor", kTestFloorAlbedo, make_plane({200, 200})); }

}  // namespace

// Contact occlusion everywhere: boxes and spheres resting on the floor, one box against another,
// a sphere against a box, a box stacked on a box. Its configs give the camera.
SceneDefinition contact_scene() {
  auto geometry = [] {
    return std::vector<Mesh>{
        placed("floor", kTestFloorAlbedo, make_plane({40, 40})),
        placed("box_large", {0.85f, 0.35f, 0.3f}, make_box({1.5f, 1.5f, 1.5f}), placement({-1.2f, 0.75f, 0})),
        placed("box_side", {0.3f, 0.5f, 0.85f}, make_box({1.3f, 0.8f, 0.8f}), placement({0.2f, 0.4f, 0.3f})),
        placed("box_top", {0.9f, 0.8f, 0.3f}, make_box({0.8f, 0.5f, 0.8f}), placement({-1.2f, 1.75f, 0})),
        placed("sphere", {0.4f, 0.8f, 0.45f}, make_sphere(0.7f), placement({1.6f, 0.7f, 0.4f})),
        placed("sphere_small", {0.8f, 0.8f, 0.85f}, make_sphere(0.35f), placement({0.3f, 0.35f, 1.6f})),
    };
  };
  return {"default", "boxes and spheres in contact on a floor", {}, {}, geometry};
}

// Nothing occludes anything: visibility 1 everywhere.
SceneDefinition plane_scene() {
  return {"plane",
          "one 200 m floor: visibility is 1 everywhere",
          {{"oblique", {{0, 1.6f, 0}, {0, 0, -4}, 60}}, {"high", {{0, 5, 1}, {0, 0, 0}, 60}}},
          {},
          [] { return std::vector<Mesh>{large_floor()}; }};
}

// A unit cube on the floor: one contact crease around its base.
SceneDefinition box_scene() {
  auto geometry = [] {
    return std::vector<Mesh>{large_floor(), placed("box", {0.8f, 0.4f, 0.3f}, make_box({1, 1, 1}), placement({0, 0.5f, 0}))};
  };
  return {"box", "a unit cube on a floor", {{"oblique", {{2.5f, 1.8f, 3}, {0, 0.4f, 0}, 50}}}, {}, geometry};
}

// A floor meeting a wall at a right angle along the x axis; both 50 m deep.
SceneDefinition corner_scene() {
  auto geometry = [] {
    return std::vector<Mesh>{
        placed("floor", kTestFloorAlbedo, make_plane({100, 50}), placement({0, 0, 25})),
        placed("wall", {0.7f, 0.72f, 0.75f}, make_plane({100, 50}), placement({0, 25, 0}, {90, 0, 0})),
    };
  };
  return {"corner",
          "a floor meeting a 50 m wall at a right angle",
          {{"front", {{0, 1.5f, 4}, {0, 0.5f, 0}, 50}}, {"oblique", {{3, 2, 4}, {0, 0.5f, 0}, 50}}},
          {},
          geometry};
}

// A unit sphere resting on the floor at the origin.
SceneDefinition sphere_on_plane_scene() {
  auto geometry = [] {
    return std::vector<Mesh>{large_floor(),
                             placed("sphere", {0.8f, 0.8f, 0.85f}, make_sphere(1.0f, 48), placement({0, 1, 0}))};
  };
  return {"sphere_on_plane",
          "a unit sphere resting on a floor",
          {{"side", {{0, 1, 5}, {0, 0.6f, 0}, 50}}, {"above", {{0, 4, 3}, {0, 0.5f, 0}, 50}}},
          {{"orbit", 120, OrbitPath{{0, 0.5f, 0}, 5, 1.5f, 0, 360, 50}}},
          geometry};
}

}  // namespace aolab
