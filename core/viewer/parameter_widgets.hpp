// ImGui widgets made from a plugin's parameter declarations, never written per plugin: a slider
// over the declared range with its unit for numbers, a checkbox for flags, a combo for choices,
// one slider per element for lists; the declared doc as tooltip and a reset to the default.
#pragma once

#include <aolab/host.hpp>

namespace aolab {

// One widget per parameter of `params`, edited in place; true when the user changed a value.
bool parameter_widgets(ParamValues& params);

}  // namespace aolab
