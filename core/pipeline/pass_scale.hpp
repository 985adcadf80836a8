// A pass's `scale:`, the fraction of the frame's resolution it runs at. A scaled pass reads the
// frame's depth and normal downsampled (once per scale and frame, shared by every pass at that
// scale), reads other inputs only from passes at its own scale, and its outputs reach full-
// resolution readers through a depth- and normal-aware upsample (reduced_resolution.hpp).
#pragma once

#include "io/config_node.hpp"
#include "pipeline/pipeline_config.hpp"

#include <optional>

namespace aolab {

// The scales a pass may run at.
inline constexpr float kPassScales[] = {1.0f, 0.5f, 0.25f};

// `scale: F`, where F must be one of kPassScales; 1 where the node is absent.
PassScale read_scale(const std::optional<ConfigNode>& node);

// Once the wiring is checked: every scaled pass reads depth, takes at full resolution only depth
// and normal, other inputs from its own scale, and reads them from the same passes as every other
// pass at its scale.
void check_scales(const PipelineConfig& config);

}  // namespace aolab
