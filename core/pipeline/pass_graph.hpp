// What of a pipeline actually runs: the final pass and, transitively, the passes it reads, in an
// order that runs producers first. A pass nothing reads is dropped, and so is any output nothing
// reads, so a pass can skip writing it.
#pragma once

#include "pipeline/pipeline_config.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace aolab {

struct PassGraph {
  struct Input {
    std::string slot;    // an input of the node's plugin
    int producer;        // index into PipelineConfig::passes
    std::string output;  // an output of the producer's plugin
  };

  struct Node {
    int pass;                               // index into PipelineConfig::passes
    std::vector<std::string> used_outputs;  // in the plugin's declaration order
    std::vector<Input> inputs;
  };

  std::vector<Node> nodes;  // producers before consumers, otherwise in config order
  int final_pass = -1;      // the last pass of the config: the pipeline's output, all of it used

  // Where in `nodes` config pass `pass` runs; throws std::out_of_range for a dropped pass.
  std::size_t position_of(int pass) const;
};

// `config` must be valid, as load_pipeline returns it.
PassGraph build_pass_graph(const PipelineConfig& config);

}  // namespace aolab
