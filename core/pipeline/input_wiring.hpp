// Checks on pass inputs that need every pass read first: each names an existing pass's output of
// the format and size the slot expects, every required input is bound, and no pass depends on
// itself, directly or around a cycle.
#pragma once

#include "pipeline/pipeline_config.hpp"

namespace aolab {

void check_wiring(const PipelineConfig& config);

}  // namespace aolab
