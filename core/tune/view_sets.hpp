// The views `aolab tune` fits and validates on unless it is given others: the tuning set spans
// what AO must get right (contact creases, an interior, thin parts, open ground and far geometry)
// and the validation set holds other views of the same kinds, never fitted, to show whether a tune
// generalises.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace aolab {

struct SceneView {
  std::optional<std::string> scene;  // the config's when empty
  std::optional<std::string> view;   // the config's camera when empty
};

// default (the config's camera), forge/front, creature/three_quarter, village/street.
const std::vector<SceneView>& tuning_views();
// forge/anvil, creature/back, village/aerial, bunny/profile.
const std::vector<SceneView>& validation_views();

}  // namespace aolab
