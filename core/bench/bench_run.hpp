// `aolab bench`: every combination of a shard that its folder does not hold yet, rendered, timed
// and compared with its reference, one row at a time.
#pragma once

#include "bench/combination.hpp"
#include "bench/shard.hpp"
#include "bench/sweep.hpp"
#include "bench/sweep_identity.hpp"
#include "gl/context.hpp"
#include "pipeline/pipeline_config.hpp"
#include "plugin/plugin_registry.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace aolab {

// A sweep read, expanded and validated: nothing about it can fail any more before rendering.
struct BenchPlan {
  Sweep sweep;
  std::vector<Combination> combinations;  // the whole sweep
  std::vector<PipelineConfig> configs;    // one per combination
  Shard shard;
  SweepIdentity identity;
};

// Reads and checks everything; throws ConfigError naming the sweep file's line for any problem.
BenchPlan plan_bench(const std::filesystem::path& sweep_file, const Shard& shard, bool quick,
                     const PluginRegistry& plugins);

struct BenchProgress {
  std::function<void(int done, int total)> rows;  // this run's rows: done of those it has to do
  std::function<void(const std::string& what, int done, int total)> reference;
};

struct BenchOutcome {
  int in_shard = 0;
  int already_done = 0;  // found in the folder and skipped
  int rendered = 0;
};

// Renders through the backend `context_request` asks for, from a context of its own.
BenchOutcome run_bench(const BenchPlan& plan, const PluginRegistry& plugins, const std::filesystem::path& folder,
                       const ContextRequest& context_request, const BenchProgress& progress);

}  // namespace aolab
