// Scenes for checking techniques: small, exact geometry whose ambient occlusion is known in closed
// form (plane, corner, sphere_on_plane), contact creases (default, box), and the cases screen-space
// AO is known to get wrong (thin, poles, steps, edge). docs/scenes.md gives each one's exact geometry.
#pragma once

#include "scene/scene_definition.hpp"

#include <glm/vec3.hpp>

namespace aolab {

inline constexpr glm::vec3 kTestFloorAlbedo{0.75f, 0.75f, 0.72f};

SceneDefinition contact_scene();  // "default"
SceneDefinition plane_scene();
SceneDefinition box_scene();
SceneDefinition corner_scene();
SceneDefinition sphere_on_plane_scene();
SceneDefinition thin_scene();
SceneDefinition poles_scene();
SceneDefinition steps_scene();
SceneDefinition edge_scene();

}  // namespace aolab
