// The forge: an old blacksmith's workshop, open at the front (+z). Stone walls with a window, a
// timber roof on tie beams and rafters, a brick hearth and chimney, an anvil on a stump, a quench
// tub, a workbench and tool rack, a grindstone, barrels and a log pile.
#include "scene/lathe.hpp"
#include "scene/mesh_ops.hpp"
#include "scene/primitives.hpp"
#include "scene/study_scenes.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace aolab {
namespace {

struct Materials {
  Mesh ground{"ground", {}, {}, {}, {0.5f, 0.45f, 0.38f}};
  Mesh stone{"stone", {}, {}, {}, {0.56f, 0.53f, 0.49f}};
  Mesh brick{"brick", {}, {}, {}, {0.58f, 0.32f, 0.24f}};
  Mesh timber{"timber", {}, {}, {}, {0.45f, 0.31f, 0.19f}};
  Mesh roof{"roof", {}, {}, {}, {0.36f, 0.3f, 0.24f}};
  Mesh iron{"iron", {}, {}, {}, {0.28f, 0.28f, 0.3f}};
  Mesh coal{"coal", {}, {}, {}, {0.12f, 0.1f, 0.09f}};

  std::vector<Mesh> all() && {
    return {std::move(ground), std::move(stone), std::move(brick), std::move(timber), std::move(roof),
            std::move(iron), std::move(coal)};
  }
};

// Walls 3 m high and 0.4 m thick around x in [-3.8, 3.8], z in [-2.8, 3]; a window in the left
// wall; the back gable closes the roof.
void add_walls(Materials& m) {
  add_box(m.stone, {0, 1.5f, -3}, {8.4f, 3, 0.4f});
  add_box(m.stone, {4, 1.5f, 0.1f}, {0.4f, 3, 5.8f});
  add_box(m.stone, {-4, 0.5f, 0.1f}, {0.4f, 1, 5.8f});   // below the window
  add_box(m.stone, {-4, 2.5f, 0.1f}, {0.4f, 1, 5.8f});   // above it
  add_box(m.stone, {-4, 1.5f, -1.7f}, {0.4f, 1, 2.2f});  // behind it
  add_box(m.stone, {-4, 1.5f, 1.8f}, {0.4f, 1, 2.4f});   // in front of it
  add_box(m.timber, {-3.75f, 1.0f, 0}, {0.2f, 0.05f, 1.3f});  // the sill
  append(m.stone, make_prism({0.4f, 1.6f, 8.4f}), placement({0, 3.8f, -3}, {0, 90, 0}));
}

// Front posts and lintel, tie beams, wall plates, the ridge, and rafters under two roof slabs
// rising from the eaves (x = +-4.4, y = 3) to the ridge (x = 0, y = 4.6).
void add_roof(Materials& m) {
  for (float x : {-3.95f, 3.95f}) add_box(m.timber, {x, 1.5f, 2.9f}, {0.3f, 3, 0.3f});
  add_box(m.timber, {0, 2.85f, 2.9f}, {8.4f, 0.3f, 0.3f});
  for (float z : {-1.6f, -0.2f, 1.2f}) add_box(m.timber, {0, 2.85f, z}, {8, 0.25f, 0.25f});
  for (float x : {-4.0f, 4.0f}) add_box(m.timber, {x, 3.08f, 0}, {0.35f, 0.16f, 6.4f});
  add_box(m.timber, {0, 4.6f, 0}, {0.2f, 0.25f, 6.6f});
  const float pitch = std::atan2(1.6f, 4.4f);
  const float pitch_deg = glm::degrees(pitch);
  const float rafter = std::hypot(4.4f, 1.6f);
  const glm::vec2 up_slope_normal(std::sin(pitch), std::cos(pitch));
  for (float side : {-1.0f, 1.0f}) {
    const glm::vec3 rotation(0, 0, -side * pitch_deg);
    for (int i = 0; i < 8; ++i) add_box(m.timber, {side * 2.2f, 3.8f, -2.8f + 0.8f * i}, {rafter, 0.14f, 0.1f}, rotation);
    const glm::vec2 slab = glm::vec2(2.3f, 3.76f) + 0.12f * up_slope_normal;
    add_box(m.roof, {side * slab.x, slab.y, 0}, {rafter + 0.3f, 0.1f, 6.8f}, rotation);
  }
}

// A brick hearth against the back wall with a coal bed, a hood and a chimney through the roof, and
// bellows beside it.
void add_hearth(Materials& m) {
  add_box(m.brick, {-2.3f, 0.45f, -2.15f}, {1.8f, 0.9f, 1.3f});
  add_box(m.coal, {-2.3f, 0.93f, -2.15f}, {1.2f, 0.06f, 0.8f});
  add_box(m.brick, {-2.3f, 2.0f, -2.3f}, {1.5f, 0.6f, 1.0f});
  add_box(m.brick, {-2.3f, 3.3f, -2.55f}, {0.6f, 2.4f, 0.5f});
  add_box(m.timber, {-1.05f, 0.75f, -2.3f}, {0.35f, 0.22f, 0.75f}, {0, 0, 12});
  append(m.iron, make_cylinder(0.04f, 0.3f, 12), placement({-1.35f, 0.8f, -2.3f}, {0, 0, 90}));
}

// A horn tapering to a point along its axis (y), 0.32 m long.
Mesh make_horn() {
  const glm::vec2 cap[] = {{0, 0}, {0.09f, 0}};
  const glm::vec2 taper[] = {{0.09f, 0}, {0.086f, 0.08f}, {0.072f, 0.16f}, {0.046f, 0.24f}, {0, 0.32f}};
  std::vector<ProfilePoint> profile = flat_profile(cap);
  for (const ProfilePoint& point : smooth_profile(taper)) profile.push_back(point);
  return make_lathe(profile, 16);
}

// The anvil on its stump, and a quench tub beside it.
void add_anvil(Materials& m) {
  const glm::vec3 base(0.4f, 0, -0.6f);
  append(m.timber, make_cylinder(0.28f, 0.5f, 24), placement(base + glm::vec3(0, 0.25f, 0)));
  add_box(m.iron, base + glm::vec3(0, 0.54f, 0), {0.5f, 0.08f, 0.34f});
  add_box(m.iron, base + glm::vec3(0, 0.66f, 0), {0.26f, 0.16f, 0.2f});
  add_box(m.iron, base + glm::vec3(0, 0.8f, 0), {0.62f, 0.12f, 0.22f});
  add_box(m.iron, base + glm::vec3(-0.35f, 0.82f, 0), {0.12f, 0.08f, 0.18f});
  append(m.iron, make_horn(), placement(base + glm::vec3(0.31f, 0.81f, 0), {0, 0, -90}));
  // An open tub: outer wall, rim, inner wall, inner floor.
  const glm::vec2 tub[] = {{0, 0}, {0.35f, 0}, {0.38f, 0.5f}, {0.34f, 0.5f}, {0.32f, 0.06f}, {0, 0.06f}};
  append(m.timber, make_lathe(flat_profile(tub), 24), placement({1.4f, 0, -0.1f}));
}

// A barrel standing on its bottom: a bellied side between recessed heads, four iron hoops.
void add_barrel(Materials& m, const glm::mat4& where) {
  constexpr float kHeight = 0.9f, kEnd = 0.27f, kBelly = 0.32f, kRecess = 0.03f;
  constexpr int kSegments = 32;
  auto radius_at = [](float y) {
    const float t = 2.0f * y / kHeight - 1.0f;
    return kBelly - (kBelly - kEnd) * t * t;
  };
  std::vector<glm::vec2> side;
  for (int i = 0; i <= 12; ++i) side.push_back({radius_at(kHeight * i / 12.0f), kHeight * i / 12.0f});
  const glm::vec2 bottom[] = {{0, kRecess}, {kEnd - 0.025f, kRecess}, {kEnd - 0.025f, 0}, {kEnd, 0}};
  const glm::vec2 top[] = {{kEnd, kHeight}, {kEnd - 0.025f, kHeight}, {kEnd - 0.025f, kHeight - kRecess},
                           {0, kHeight - kRecess}};
  std::vector<ProfilePoint> profile = flat_profile(bottom);
  for (const auto& part : {smooth_profile(side), flat_profile(top)}) profile.insert(profile.end(), part.begin(), part.end());
  append(m.timber, make_lathe(profile, kSegments), where);
  for (float at : {0.1f, 0.28f, 0.68f, 0.86f}) {
    const float y0 = kHeight * at, y1 = y0 + 0.035f;
    const float r = std::max(radius_at(y0), radius_at(y1)) + 0.001f;
    const glm::vec2 hoop[] = {{r, y0}, {r + 0.008f, y0}, {r + 0.008f, y1}, {r, y1}};
    append(m.iron, make_lathe(flat_profile(hoop), kSegments), where);
  }
}

// Along the right wall: a workbench with a vice, hammers and tongs on it.
void add_workbench(Materials& m) {
  add_box(m.timber, {3.35f, 0.9f, -1.1f}, {0.8f, 0.08f, 2.6f});
  add_box(m.timber, {3.35f, 0.25f, -1.1f}, {0.7f, 0.04f, 2.4f});
  for (float x : {3.05f, 3.65f})
    for (float z : {-2.3f, 0.1f}) add_box(m.timber, {x, 0.43f, z}, {0.08f, 0.86f, 0.08f});
  add_box(m.iron, {3.1f, 1.0f, 0.05f}, {0.14f, 0.12f, 0.18f});
  for (int i = 0; i < 3; ++i) {
    const float z = -2.0f + 0.35f * static_cast<float>(i);
    append(m.timber, make_cylinder(0.016f, 0.34f, 12), placement({3.3f, 0.96f, z}, {0, 0, 90}));
    add_box(m.iron, {3.1f, 0.97f, z}, {0.05f, 0.05f, 0.12f});
  }
  for (float angle : {-4.0f, 4.0f}) add_box(m.iron, {3.4f, 0.955f, -0.7f}, {0.5f, 0.015f, 0.02f}, {0, angle, 0});
}

// Above the bench, six tools hanging from pegs in a batten.
void add_tool_rack(Materials& m) {
  add_box(m.timber, {3.76f, 1.75f, -1.2f}, {0.05f, 0.1f, 2.4f});
  for (int i = 0; i < 6; ++i) {
    const float z = -2.2f + 0.4f * static_cast<float>(i);
    append(m.timber, make_cylinder(0.012f, 0.1f, 8), placement({3.69f, 1.75f, z}, {0, 0, 90}));
    append(m.timber, make_cylinder(0.015f, 0.45f, 12), placement({3.66f, 1.48f, z}));
    add_box(m.iron, {3.66f, 1.22f, z}, {0.05f, 0.09f, i % 2 ? 0.16f : 0.05f});
  }
}

// Logs lying along z, stacked 4, 3, 2, 1, and a grindstone on its frame, by the front.
void add_yard(Materials& m) {
  for (int row = 0; row < 4; ++row)
    for (int i = 0; i < 4 - row; ++i)
      append(m.timber, make_cylinder(0.08f, 0.9f, 14),
             placement({2.95f + 0.165f * static_cast<float>(i) + 0.0825f * static_cast<float>(row),
                        0.08f + 0.14f * static_cast<float>(row), 1.5f},
                       {90, 0, 0}));
  append(m.stone, make_cylinder(0.35f, 0.1f, 32), placement({1.9f, 0.75f, 2.2f}, {0, 0, 90}));
  append(m.iron, make_cylinder(0.02f, 0.5f, 8), placement({1.9f, 0.75f, 2.2f}, {0, 0, 90}));
  for (float x : {1.72f, 2.08f}) add_box(m.timber, {x, 0.37f, 2.2f}, {0.06f, 0.74f, 0.5f});
}

std::vector<Mesh> forge_geometry() {
  Materials m;
  append(m.ground, make_plane({24, 24}));
  add_walls(m);
  add_roof(m);
  add_hearth(m);
  add_anvil(m);
  add_workbench(m);
  add_tool_rack(m);
  add_yard(m);
  add_barrel(m, placement({-3.2f, 0, 2.3f}));
  add_barrel(m, placement({-2.5f, 0, 2.55f}));
  add_barrel(m, placement({-3.25f, 0, 1.55f}));
  add_barrel(m, placement({-3.6f, 0.323f, -1.0f}, {90, 70, 0}));  // on its side by the hearth
  return std::move(m).all();
}

const Pose kFront{{0.6f, 1.7f, 7.5f}, {0, 1.1f, -1}, 55};
const Pose kAnvil{{2.0f, 1.45f, 1.5f}, {0.2f, 0.75f, -0.9f}, 50};

}  // namespace

SceneDefinition forge_scene() {
  return {"forge",
          "a blacksmith's workshop open at the front: walls, beams, roof, anvil, tools, barrels",
          {{"front", kFront}, {"anvil", kAnvil}},
          {{"orbit", 120, OrbitPath{{0, 1.2f, 0}, 9, 2.5f, 0, 360, 55}},
           {"walk_in", 90, KeyframePath{{kFront, {{1.0f, 1.6f, 3.2f}, {0.2f, 0.9f, -1}, 52}, kAnvil}}}},
          forge_geometry};
}

}  // namespace aolab
