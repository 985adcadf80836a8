#include "io/source_map.hpp"

namespace aolab {

SourceLocation SourceMap::locate(const YAML::Node& node, const SourceLocation& enclosing) const {
  for (const auto& [value, origin] : overrides_)
    if (node.is(value)) return origin;
  // Nodes parsed from an override's text carry marks into that text, not into the file.
  if (!enclosing.origin.empty() || node.Mark().is_null()) return enclosing;
  return position(node.Mark());
}

}  // namespace aolab
