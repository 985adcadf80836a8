// The loop of `aolab run --watch`: waits for the pipeline's sources to change, reports each change
// and error, and re-renders, until SIGINT or SIGTERM.
#pragma once

#include "pipeline/live_pipeline.hpp"

#include <functional>

namespace aolab {

// Prints one line naming the changed files, then calls `render` when the change rebuilt the
// pipeline (it prints the timings), or prints each error (the last good pipeline stays). Returns
// once SIGINT or SIGTERM arrives.
void watch_until_interrupted(LivePipeline& live, const std::function<void()>& render);

}  // namespace aolab
