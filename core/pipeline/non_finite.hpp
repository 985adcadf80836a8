// NaN and Inf in pass outputs: a broken estimator's silent failure, which metrics would average over.
#pragma once

#include "pipeline/pipeline_run.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace aolab {

struct NonFiniteOutput {
  std::string output;  // "pass.slot"
  std::size_t pixels;  // with a NaN or Inf in any channel
};

// Reads every float output of the last frame back; lists those with a non-finite value.
std::vector<NonFiniteOutput> non_finite_outputs(const PipelineRun& run);

}  // namespace aolab
