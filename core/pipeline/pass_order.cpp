#include "pipeline/pass_order.hpp"

#include <algorithm>
#include <optional>

namespace aolab {
namespace {

std::optional<int> first_ready(const PipelineConfig& config, const std::vector<bool>& placed) {
  const auto producers_placed = [&](const PassConfig& pass) {
    return std::all_of(pass.inputs.begin(), pass.inputs.end(),
                       [&](const InputBinding& input) { return placed[config.pass_index(input.pass)]; });
  };
  for (std::size_t i = 0; i < config.passes.size(); ++i)
    if (!placed[i] && producers_placed(config.passes[i])) return static_cast<int>(i);
  return std::nullopt;
}

}  // namespace

std::vector<int> dependency_order(const PipelineConfig& config) {
  std::vector<bool> placed(config.passes.size(), false);
  std::vector<int> order;
  while (const std::optional<int> next = first_ready(config, placed)) {
    placed[*next] = true;
    order.push_back(*next);
  }
  return order;
}

}  // namespace aolab
