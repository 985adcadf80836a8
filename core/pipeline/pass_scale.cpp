#include "pipeline/pass_scale.hpp"

#include "io/config_values.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <string>

namespace aolab {
namespace {

// The inputs a scaled pass takes from a full-resolution pass: the geometry the host downsamples.
bool is_downsampled(const std::string& slot) { return slot == "depth" || slot == "normal"; }

[[noreturn]] void fail_scale(const PassConfig& pass, const std::string& why) {
  throw ConfigError(pass.scale.location,
                    "pass '" + pass.name + "' cannot run at scale " + format_number(pass.scale.factor) + ": " + why);
}

const InputBinding* find_input(const PassConfig& pass, const std::string& slot) {
  const auto input = std::find_if(pass.inputs.begin(), pass.inputs.end(),
                                  [&](const InputBinding& binding) { return binding.slot == slot; });
  return input == pass.inputs.end() ? nullptr : &*input;
}

void check_input(const PipelineConfig& config, const PassConfig& pass, const InputBinding& input) {
  const PassConfig& producer = config.passes[config.pass_index(input.pass)];
  if (producer.scale.factor == pass.scale.factor) return;
  const std::string source = "its input '" + input.slot + "' comes from '" + input.pass + "." + input.output +
                             "' at scale " + format_number(producer.scale.factor);
  if (producer.scale.factor != 1.0f) fail_scale(pass, source + ", and a scaled pass reads scaled images only at its own scale");
  if (!is_downsampled(input.slot)) fail_scale(pass, source + ", and only depth and normal are downsampled");
}

// Every pass at one scale reads its geometry from the same outputs, downsampled once.
struct SharedGeometry {
  std::map<std::string, const InputBinding*> first;  // slot -> the first pass's binding

  void check(const PassConfig& pass) {
    for (const InputBinding& input : pass.inputs) {
      if (!is_downsampled(input.slot)) continue;
      const auto [known, added] = first.emplace(input.slot, &input);
      if (!added && (known->second->pass != input.pass || known->second->output != input.output))
        fail_scale(pass, "its " + input.slot + " comes from '" + input.pass + "." + input.output +
                             "' but another pass at this scale reads '" + known->second->pass + "." +
                             known->second->output + "' (one downsample serves every pass at a scale)");
    }
    const auto depth = first.find("depth"), normal = first.find("normal");
    if (depth != first.end() && normal != first.end() && depth->second->pass != normal->second->pass)
      fail_scale(pass, "the passes at this scale read depth from '" + depth->second->pass + "' and normal from '" +
                           normal->second->pass + "'; the downsample takes both from one pass");
  }
};

}  // namespace

PassScale read_scale(const std::optional<ConfigNode>& node) {
  if (!node) return {};
  const double scale = read_number(*node);
  if (std::find(std::begin(kPassScales), std::end(kPassScales), scale) == std::end(kPassScales))
    node->fail(node->key() + " = " + node->yaml().Scalar() + " is not a supported scale: use 1, 0.5 or 0.25");
  return {static_cast<float>(scale), node->location()};
}

void check_scales(const PipelineConfig& config) {
  std::map<float, SharedGeometry> geometry;
  for (const PassConfig& pass : config.passes) {
    if (pass.scale.factor == 1.0f) continue;
    const InputBinding* depth = find_input(pass, "depth");
    if (!depth || config.passes[config.pass_index(depth->pass)].scale.factor != 1.0f)
      fail_scale(pass, "it reads no full-resolution depth to downsample");
    for (const InputBinding& input : pass.inputs) check_input(config, pass, input);
    geometry[pass.scale.factor].check(pass);
  }
}

}  // namespace aolab
