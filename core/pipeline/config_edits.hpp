// The edits a live session made to a pipeline, carried over to its config file read again: what
// keeps the viewer's slider values, camera, size and technique switches across a reload.
#pragma once

#include "pipeline/pipeline_config.hpp"

#include <string>
#include <vector>

namespace aolab {

struct CarriedEdits {
  PipelineConfig config;             // `reread` with the edits that still apply
  std::vector<std::string> dropped;  // one line per edit the file overrode: "ao.radius (the file now says 1.2)"
};

// `edited` is `loaded` (the file as read before) as the session changed it; `reread` is the file read
// again. An edit is kept where the file did not change what it edited, and dropped (named) where it
// did. A parameter is matched by pass name and id, a technique switch by pass name. Throws
// ConfigError when a kept technique switch no longer fits the re-read pipeline's wiring.
CarriedEdits carry_edits(const PipelineConfig& loaded, const PipelineConfig& edited, PipelineConfig reread);

}  // namespace aolab
