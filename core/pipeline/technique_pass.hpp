// Which pass of a pipeline runs the AO technique, and the parameters that technique runs with.
#pragma once

#include "pipeline/pipeline_config.hpp"

namespace aolab {

// A pass that computes AO: a base technique or a wrapper of one.
bool is_technique_pass(const PassConfig& pass);

// The parameters of the technique a pass runs: the ones whose plugin declares an AO radius, the
// pass's own or its base's; null when neither does.
const ParamValues* technique_params(const PassConfig& pass);

// The first technique pass (is_technique_pass); -1 when there is none.
int technique_pass(const PipelineConfig& config);

}  // namespace aolab
