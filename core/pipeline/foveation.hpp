// A pass's `foveation:` option: fewer taps away from where the viewer looks (docs/foveation.md).
// The host turns it into the uniforms of common/foveation.glsl for every draw of the pass.
#pragma once

#include "io/config_node.hpp"

#include <aolab/plugin.hpp>

#include <glm/vec2.hpp>

namespace aolab {

struct Foveation {
  glm::vec2 center{0.5f, 0.5f};  // where the viewer looks, in [0, 1]^2 of the visible frame (y up)
  double inner_deg = 10;         // eccentricity up to which every tap runs
  double outer_deg = 30;         // eccentricity from which min_fraction of them run
  double min_fraction = 0.25;    // in (0, 1]

  bool operator==(const Foveation&) const = default;
};

// `node` is the pass's `foveation` map; `plugin` must declare a foveated_count.
Foveation read_foveation(const ConfigNode& node, const PluginDescriptor& plugin);

}  // namespace aolab
