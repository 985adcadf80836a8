#include "pipeline/technique_pass.hpp"

#include "pipeline/descriptor_lookup.hpp"

namespace aolab {

bool is_technique_pass(const PassConfig& pass) {
  return pass.descriptor->base_technique || pass.descriptor->wraps_base;
}

const ParamValues* technique_params(const PassConfig& pass) {
  if (pass.base && find_role(*pass.base->params.plugin, ParamRole::Radius)) return &pass.base->params;
  if (find_role(*pass.descriptor, ParamRole::Radius)) return &pass.params;
  return nullptr;
}

int technique_pass(const PipelineConfig& config) {
  for (std::size_t i = 0; i < config.passes.size(); ++i)
    if (is_technique_pass(config.passes[i])) return static_cast<int>(i);
  return -1;
}

}  // namespace aolab
