// An order to run a pipeline's passes in.
#pragma once

#include "pipeline/pipeline_config.hpp"

#include <vector>

namespace aolab {

// Indices into config.passes with every pass after the passes it reads and otherwise in config
// order. Passes on a cycle, and passes that read from one, are left out. Every input must name an
// existing pass.
std::vector<int> dependency_order(const PipelineConfig& config);

}  // namespace aolab
