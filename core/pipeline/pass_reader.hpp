// One entry of a config's `passes`, checked against its plugin. Whether the passes its inputs
// name exist, and fit, is checked once all passes are read (see input_wiring.hpp).
#pragma once

#include "io/config_node.hpp"
#include "pipeline/pipeline_config.hpp"
#include "plugin/plugin_registry.hpp"

namespace aolab {

PassConfig read_pass(const ConfigNode& node, const PluginRegistry& plugins);

}  // namespace aolab
