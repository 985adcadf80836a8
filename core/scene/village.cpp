// The village: six two-storey houses along a street, on a ground plane. Each house has a stone
// plinth, plastered walls with a storey band, framed windows with sills and shutters, a door, a
// tiled gable roof and a chimney: creases and overhangs everywhere, at several scales.
#include "scene/mesh_ops.hpp"
#include "scene/primitives.hpp"
#include "scene/study_scenes.hpp"

#include <glm/trigonometric.hpp>

#include <cmath>

namespace aolab {
namespace {

constexpr float kStorey = 2.7f;
constexpr float kPlinth = 0.4f;
constexpr float kEaves = kPlinth + 2 * kStorey;
constexpr float kPitchDeg = 40.0f;
constexpr float kBay = 1.6f;  // window spacing along a wall
constexpr int kTilesPerCourse = 6;
constexpr float kCourse = 0.36f;  // tile courses' spacing down the slope

struct House {
  glm::vec2 position;  // centre of the footprint on the ground (x, z)
  float yaw_deg;       // 0: the front faces +z
  int bays;            // windows per storey along the front
  float depth;
  glm::vec3 plaster;
  glm::vec3 roof;
};

const House kHouses[] = {
    {{-13, -9}, 0, 4, 6.0f, {0.86f, 0.8f, 0.68f}, {0.55f, 0.27f, 0.2f}},
    {{0, -9.5f}, 0, 5, 7.0f, {0.78f, 0.82f, 0.8f}, {0.35f, 0.33f, 0.36f}},
    {{13, -9}, 0, 3, 6.5f, {0.9f, 0.86f, 0.8f}, {0.5f, 0.3f, 0.22f}},
    {{-12.5f, 9}, 180, 3, 6.5f, {0.8f, 0.72f, 0.6f}, {0.38f, 0.34f, 0.32f}},
    {{0.5f, 9.5f}, 180, 4, 7.0f, {0.88f, 0.84f, 0.72f}, {0.55f, 0.3f, 0.22f}},
    {{13, 9}, 180, 5, 6.0f, {0.76f, 0.78f, 0.84f}, {0.4f, 0.36f, 0.35f}},
};

struct Parts {
  Mesh stone{"stone", {}, {}, {}, {0.55f, 0.53f, 0.5f}};
  Mesh trim{"trim", {}, {}, {}, {0.92f, 0.91f, 0.88f}};
  Mesh timber{"timber", {}, {}, {}, {0.38f, 0.26f, 0.17f}};
  Mesh glass{"glass", {}, {}, {}, {0.12f, 0.14f, 0.17f}};
  std::vector<Mesh> plaster, roofs;  // one per house
};

// A window centred at `center` on a wall whose outward normal is +z in `wall` space: a dark
// pane, a frame standing out of the wall, a sill below and a shutter either side.
void add_window(Parts& parts, const glm::mat4& wall, glm::vec3 center) {
  Mesh window;
  add_box(window, center + glm::vec3(0, 0, 0.01f), {0.8f, 1.2f, 0.02f});
  Mesh frame;
  add_box(frame, center + glm::vec3(0, 0.63f, 0.05f), {0.96f, 0.08f, 0.1f});
  add_box(frame, center + glm::vec3(0, -0.63f, 0.05f), {0.96f, 0.08f, 0.1f});
  for (float x : {-0.44f, 0.44f}) add_box(frame, center + glm::vec3(x, 0, 0.05f), {0.08f, 1.18f, 0.1f});
  add_box(frame, center + glm::vec3(0, -0.7f, 0.1f), {1.1f, 0.06f, 0.2f});  // sill
  Mesh shutters;
  for (float x : {-0.74f, 0.74f}) add_box(shutters, center + glm::vec3(x, 0, 0.06f), {0.44f, 1.2f, 0.04f});
  append(parts.glass, window, wall);
  append(parts.trim, frame, wall);
  append(parts.timber, shutters, wall);
}

// A door with its frame and a step, at `x` along a wall (wall space as for add_window).
void add_door(Parts& parts, const glm::mat4& wall, float x) {
  Mesh door, frame, step;
  add_box(door, {x, kPlinth + 1.05f, 0.02f}, {1.0f, 2.1f, 0.04f});
  add_box(frame, {x, kPlinth + 2.15f, 0.06f}, {1.24f, 0.12f, 0.12f});
  for (float side : {-0.56f, 0.56f}) add_box(frame, {x + side, kPlinth + 1.05f, 0.06f}, {0.12f, 2.1f, 0.12f});
  add_box(step, {x, kPlinth * 0.5f, 0.3f}, {1.3f, kPlinth, 0.6f});
  append(parts.timber, door, wall);
  append(parts.trim, frame, wall);
  append(parts.stone, step, wall);
}

// Windows on both storeys of all four walls; the door replaces the middle window of the front's
// ground floor.
void add_openings(Parts& parts, const glm::mat4& house, float width, float depth, int bays) {
  struct Wall {
    float yaw_deg, offset, length;
    int windows;
  };
  const Wall walls[] = {{0, depth / 2, width, bays}, {180, depth / 2, width, bays},
                        {90, width / 2, depth, 2}, {-90, width / 2, depth, 2}};
  for (const Wall& wall : walls) {
    const glm::mat4 frame = house * placement({0, 0, 0}, {0, wall.yaw_deg, 0}) * placement({0, 0, wall.offset});
    for (int storey = 0; storey < 2; ++storey)
      for (int i = 0; i < wall.windows; ++i) {
        const float x = (static_cast<float>(i) - 0.5f * static_cast<float>(wall.windows - 1)) * (wall.length / wall.windows);
        if (wall.yaw_deg == 0 && storey == 0 && i == wall.windows / 2)
          add_door(parts, frame, x);
        else
          add_window(parts, frame, {x, kPlinth + kStorey * storey + 1.5f, 0});
      }
  }
}

// A gable roof over `width` x `depth`: the attic, two slabs overhanging by 0.4 m, courses of tiles
// on each slab, each tile tilted to overlap the course below, and a ridge cap.
void add_roof(Mesh& roof, Mesh& plaster, const glm::mat4& house, float width, float depth) {
  const float pitch = glm::radians(kPitchDeg);
  const float rise = 0.5f * depth * std::tan(pitch);
  append(plaster, make_prism({width, rise, depth}), house * placement({0, kEaves + rise / 2, 0}));
  const float slope = (0.5f * depth + 0.4f) / std::cos(pitch);
  const float length = width + 0.8f;
  const int courses = static_cast<int>(slope / kCourse);
  for (float yaw : {0.0f, 180.0f}) {
    // In slab space z runs down the slope from the ridge and y is out of the roof.
    const glm::mat4 slab = house * placement({0, kEaves + rise, 0}, {kPitchDeg, yaw, 0});
    Mesh part;
    add_box(part, {0, 0.06f, slope / 2}, {length, 0.12f, slope});
    for (int course = 0; course < courses; ++course)
      for (int tile = 0; tile < kTilesPerCourse; ++tile) {
        const float x = (static_cast<float>(tile) + 0.5f) * length / kTilesPerCourse - length / 2;
        const float z = slope - 0.2f - kCourse * static_cast<float>(course);
        add_box(part, {x, 0.15f, z}, {length / kTilesPerCourse - 0.03f, 0.04f, kCourse + 0.07f}, {-8, 0, 0});
      }
    append(roof, part, slab);
  }
  append(roof, make_box({length, 0.16f, 0.3f}), house * placement({0, kEaves + rise + 0.12f, 0}));
}

void add_house(Parts& parts, const House& spec) {
  const float width = static_cast<float>(spec.bays) * kBay + 0.8f;
  const glm::mat4 house = placement({spec.position.x, 0, spec.position.y}, {0, spec.yaw_deg, 0});
  Mesh plaster{"plaster_" + std::to_string(parts.plaster.size() + 1), {}, {}, {}, spec.plaster};
  Mesh roof{"roof_" + std::to_string(parts.roofs.size() + 1), {}, {}, {}, spec.roof};
  append(parts.stone, make_box({width + 0.2f, kPlinth, spec.depth + 0.2f}), house * placement({0, kPlinth / 2, 0}));
  append(plaster, make_box({width, 2 * kStorey, spec.depth}), house * placement({0, kPlinth + kStorey, 0}));
  for (float height : {kPlinth + kStorey, kEaves - 0.07f})
    append(parts.trim, make_box({width + 0.12f, 0.16f, spec.depth + 0.12f}), house * placement({0, height, 0}));
  add_openings(parts, house, width, spec.depth, spec.bays);
  add_roof(roof, plaster, house, width, spec.depth);
  const glm::vec3 chimney(width / 2 - 0.8f, kEaves + 0.5f * spec.depth * std::tan(glm::radians(kPitchDeg)), -0.6f);
  append(parts.stone, make_box({0.6f, 2.2f, 0.6f}), house * placement(chimney));
  append(parts.stone, make_box({0.76f, 0.12f, 0.76f}), house * placement(chimney + glm::vec3(0, 1.16f, 0)));
  for (float x : {-0.14f, 0.14f})
    append(parts.stone, make_cylinder(0.08f, 0.3f, 12), house * placement(chimney + glm::vec3(x, 1.37f, 0)));
  parts.plaster.push_back(std::move(plaster));
  parts.roofs.push_back(std::move(roof));
}

std::vector<Mesh> village_geometry() {
  Parts parts;
  for (const House& house : kHouses) add_house(parts, house);
  std::vector<Mesh> meshes{placed("ground", {0.5f, 0.55f, 0.42f}, make_plane({60, 60})),
                           placed("street", {0.55f, 0.53f, 0.5f}, make_box({60, 0.04f, 6}), placement({0, 0.02f, 0}))};
  for (Mesh* mesh : {&parts.stone, &parts.trim, &parts.timber, &parts.glass}) meshes.push_back(std::move(*mesh));
  for (std::vector<Mesh>* list : {&parts.plaster, &parts.roofs})
    for (Mesh& mesh : *list) meshes.push_back(std::move(mesh));
  return meshes;
}

const Pose kStreet{{-20, 1.7f, 1.2f}, {6, 3, -1}, 60};
const Pose kAerial{{22, 24, 30}, {0, 2, 0}, 45};

}  // namespace

SceneDefinition village_scene() {
  return {"village",
          "six two-storey houses with tiled roofs along a street",
          {{"street", kStreet}, {"aerial", kAerial}},
          {{"orbit", 120, OrbitPath{{0, 3, 0}, 32, 14, 0, 360, 45}},
           {"street_walk", 120, KeyframePath{{kStreet, {{0, 1.7f, 0.5f}, {12, 3, -2}, 60}, {{18, 1.7f, -1}, {30, 3, -1}, 60}}}}},
          village_geometry};
}

}  // namespace aolab
