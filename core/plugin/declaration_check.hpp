// What the host checks of a plugin's declaration before it registers the plugin: the facts that
// the tools rely on and the compiler cannot see (one radius, in metres; conditions on inputs that
// name a declared choice).
#pragma once

#include <aolab/plugin.hpp>

#include <optional>
#include <string>

namespace aolab {

// The first thing wrong with `plugin`'s declaration, or nothing.
std::optional<std::string> declaration_problem(const PluginDescriptor& plugin);

}  // namespace aolab
