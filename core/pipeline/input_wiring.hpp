// Checks on pass inputs that need every pass read first: each names an existing pass's output of
// the format and size the slot expects, every required input is bound (a wrapper's own and those
// its base reads, which it hands down, including those a parameter's value requires), and no pass
// depends on itself, directly or around a cycle.
#pragma once

#include "pipeline/pipeline_config.hpp"

namespace aolab {

void check_wiring(const PipelineConfig& config);

// Whether a pass whose parameters are `params` reads input `slot`: a required slot always, an
// optional one while its required_when holds.
bool input_required(const SlotInfo& slot, const ParamValues& params);

}  // namespace aolab
