#include "pipeline/pass_graph.hpp"

#include "pipeline/descriptor_lookup.hpp"
#include "pipeline/pass_order.hpp"

#include <set>
#include <stdexcept>

namespace aolab {
namespace {

struct Usage {
  std::vector<bool> live;                      // the final pass needs it, directly or not
  std::vector<std::set<std::string>> outputs;  // per pass: the outputs live passes read
};

// Walks inputs back from the final pass.
Usage trace_usage(const PipelineConfig& config, int final_pass) {
  Usage usage{std::vector<bool>(config.passes.size(), false), std::vector<std::set<std::string>>(config.passes.size())};
  for (const SlotInfo& output : outputs_of(*config.passes[final_pass].descriptor))
    usage.outputs[final_pass].insert(output.name);
  usage.live[final_pass] = true;
  std::vector<int> pending{final_pass};
  while (!pending.empty()) {
    const PassConfig& consumer = config.passes[pending.back()];
    pending.pop_back();
    for (const InputBinding& input : consumer.inputs) {
      const int producer = config.pass_index(input.pass);
      usage.outputs[producer].insert(input.output);
      if (usage.live[producer]) continue;
      usage.live[producer] = true;
      pending.push_back(producer);
    }
  }
  return usage;
}

PassGraph::Node make_node(const PipelineConfig& config, int pass, const std::set<std::string>& used_outputs) {
  const PassConfig& pass_config = config.passes[pass];
  PassGraph::Node node{pass, {}, {}};
  for (const SlotInfo& output : outputs_of(*pass_config.descriptor))
    if (used_outputs.contains(output.name)) node.used_outputs.emplace_back(output.name);
  for (const InputBinding& input : pass_config.inputs)
    node.inputs.push_back({input.slot, config.pass_index(input.pass), input.output});
  return node;
}

}  // namespace

std::size_t PassGraph::position_of(int pass) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].pass == pass) return i;
  throw std::out_of_range("pass " + std::to_string(pass) + " does not run: nothing reads it");
}

PassGraph build_pass_graph(const PipelineConfig& config) {
  PassGraph graph;
  if (config.passes.empty()) return graph;
  graph.final_pass = static_cast<int>(config.passes.size()) - 1;
  const Usage usage = trace_usage(config, graph.final_pass);
  for (const int pass : dependency_order(config))
    if (usage.live[pass]) graph.nodes.push_back(make_node(config, pass, usage.outputs[pass]));
  return graph;
}

}  // namespace aolab
