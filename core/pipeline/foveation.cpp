#include "pipeline/foveation.hpp"

#include "io/config_values.hpp"

#include <string>

namespace aolab {
namespace {

constexpr NumberRange kEccentricity{0, 180, "deg"};
constexpr NumberRange kCenter{0, 1, ""};

double read_fraction(const ConfigNode& node) {
  const double fraction = read_number(node);
  if (!(fraction > 0 && fraction <= 1))
    node.fail(node.key() + " = " + node.yaml().Scalar() + " is out of range (0, 1]: the share of the taps kept");
  return fraction;
}

}  // namespace

Foveation read_foveation(const ConfigNode& node, const PluginDescriptor& plugin) {
  if (!plugin.foveated_count)
    node.fail("plugin '" + std::string(plugin.id) + "' has no tap count to foveate; remove " + node.key());
  node.expect_keys({"center", "inner_deg", "outer_deg", "min_fraction"});
  Foveation foveation;
  if (const std::optional<ConfigNode> center = node.find("center")) foveation.center = read_vec2(*center, kCenter);
  if (const std::optional<ConfigNode> inner = node.find("inner_deg")) foveation.inner_deg = read_number(*inner, kEccentricity);
  const std::optional<ConfigNode> outer = node.find("outer_deg");
  if (outer) foveation.outer_deg = read_number(*outer, kEccentricity);
  if (const std::optional<ConfigNode> fraction = node.find("min_fraction")) foveation.min_fraction = read_fraction(*fraction);
  if (!(foveation.inner_deg < foveation.outer_deg))
    (outer ? *outer : node)
        .fail(node.key() + ": outer_deg (" + format_number(foveation.outer_deg) + ") must exceed inner_deg (" +
              format_number(foveation.inner_deg) + ")");
  return foveation;
}

}  // namespace aolab
