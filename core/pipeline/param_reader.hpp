// A pass's parameter values from its `params` map, checked against the plugin's declarations.
#pragma once

#include "io/config_node.hpp"

#include <aolab/host.hpp>

#include <optional>
#include <string>

namespace aolab {

// The plugin's defaults, overwritten by what `params` sets. Messages name each parameter as
// `<key_prefix>.<id>` ("ao.radius"), the way --set does.
ParamValues read_params(const std::optional<ConfigNode>& params, const PluginDescriptor& plugin,
                        const std::string& key_prefix);

}  // namespace aolab
