#include "pipeline/input_wiring.hpp"

#include "io/config_values.hpp"
#include "io/did_you_mean.hpp"
#include "pipeline/descriptor_lookup.hpp"
#include "pipeline/pass_order.hpp"
#include "pipeline/pass_scale.hpp"

#include <algorithm>

namespace aolab {
namespace {

std::vector<std::string_view> pass_names(const PipelineConfig& config) {
  std::vector<std::string_view> names;
  for (const PassConfig& pass : config.passes) names.emplace_back(pass.name);
  return names;
}

const PassConfig& find_producer(const PipelineConfig& config, const PassConfig& consumer, const InputBinding& input) {
  const int index = config.pass_index(input.pass);
  if (index < 0)
    throw ConfigError(input.location, "unknown pass '" + input.pass + "' in " + consumer.name + ".inputs." +
                                          input.slot + did_you_mean(input.pass, pass_names(config)));
  const PassConfig& producer = config.passes[index];
  if (&producer == &consumer)
    throw ConfigError(input.location, "pass '" + consumer.name + "' cannot read its own output '" + input.pass + "." +
                                          input.output + "'");
  return producer;
}

const SlotInfo& find_output(const PassConfig& producer, const PassConfig& consumer, const InputBinding& input) {
  const std::span<const SlotInfo> outputs = outputs_of(*producer.descriptor);
  if (const SlotInfo* output = find_slot(outputs, input.output)) return *output;
  throw ConfigError(input.location, "unknown output '" + input.output + "' of pass '" + producer.name + "' (plugin '" +
                                        producer.plugin + "') in " + consumer.name + ".inputs." + input.slot +
                                        did_you_mean(input.output, slot_names(outputs)));
}

void check_binding(const PipelineConfig& config, const PassConfig& consumer, const InputBinding& input) {
  const SlotInfo& output = find_output(find_producer(config, consumer, input), consumer, input);
  const SlotInfo& slot = *find_slot(inputs_of(*consumer.descriptor), input.slot);
  const std::string source = "'" + input.pass + "." + input.output + "'";
  const std::string expected_by = "input '" + input.slot + "' of plugin '" + consumer.plugin + "' expects ";
  if (output.format != slot.format)
    throw ConfigError(input.location,
                      source + " is " + format_name(output.format) + " but " + expected_by + format_name(slot.format));
  if (output.scale != slot.scale)
    throw ConfigError(input.location, source + " has scale " + format_number(output.scale) + " but " + expected_by +
                                          "scale " + format_number(slot.scale));
}

std::string_view chosen(const ParamValues& params, const char* id) {
  const int index = params.index_of(id);
  const ParamInfo& info = params.plugin->params[index];
  const auto value = static_cast<std::uint32_t>(params.values[static_cast<std::size_t>(index)].front());
  if (info.type == ParamType::Bool) return value ? "true" : "false";
  return info.choices[value];
}

bool condition_holds(const ParamCondition& condition, const ParamValues& params) {
  return condition.param && params.has(condition.param) && chosen(params, condition.param) == condition.choice;
}

// ", required by blur.mode = bilateral" where a parameter's value makes `slot` required.
std::string required_by(const SlotInfo& slot, const std::string& params_key) {
  if (!slot.optional) return "";
  return ", required by " + params_key + slot.required_when.param + " = " + slot.required_when.choice;
}

bool bound(const PassConfig& pass, const SlotInfo& slot) {
  return std::any_of(pass.inputs.begin(), pass.inputs.end(),
                     [&](const InputBinding& input) { return input.slot == slot.name; });
}

void check_required_inputs(const PassConfig& pass) {
  for (const SlotInfo& slot : inputs_of(*pass.descriptor))
    if (input_required(slot, pass.params) && !bound(pass, slot))
      throw ConfigError(pass.location, "missing required input '" + pass.name + ".inputs." + slot.name + "' (" +
                                           format_name(slot.format) + ") of plugin '" + pass.plugin + "'" +
                                           required_by(slot, pass.name + "."));
}

// A wrapper hands its own inputs down to its base, so it must have each one the base reads.
void check_base_inputs(const PassConfig& pass) {
  const ParamValues& base_params = pass.base->params;
  for (const SlotInfo& needed : inputs_of(*base_params.plugin)) {
    if (!input_required(needed, base_params)) continue;
    const SlotInfo* own = find_slot(inputs_of(*pass.descriptor), needed.name);
    if (!own || !bound(pass, needed) || own->format != needed.format)
      throw ConfigError(pass.location, "base plugin '" + pass.base->plugin + "' of pass '" + pass.name +
                                           "' reads input '" + needed.name + "' (" + format_name(needed.format) + ")" +
                                           required_by(needed, pass.name + ".base.") + ", which " + pass.name +
                                           ".inputs must wire");
  }
}

struct CycleStep {
  int pass;
  const InputBinding* read;  // the input by which `pass` reads the next step's pass
};

// A pass left out of the dependency order reads some pass also left out, so following such reads
// from any of them must come back to a pass already visited; the loop from there is a cycle.
std::vector<CycleStep> find_cycle(const PipelineConfig& config, const std::vector<bool>& ordered) {
  const auto reads_unordered = [&](const InputBinding& input) { return !ordered[config.pass_index(input.pass)]; };
  std::vector<CycleStep> walk;
  const auto visited = [&](int pass) {
    return std::find_if(walk.begin(), walk.end(), [&](const CycleStep& step) { return step.pass == pass; });
  };
  int current = static_cast<int>(std::find(ordered.begin(), ordered.end(), false) - ordered.begin());
  while (visited(current) == walk.end()) {
    const std::vector<InputBinding>& inputs = config.passes[current].inputs;
    const InputBinding& read = *std::find_if(inputs.begin(), inputs.end(), reads_unordered);
    walk.push_back({current, &read});
    current = config.pass_index(read.pass);
  }
  return {visited(current), walk.end()};
}

// "a -> b -> a" in the direction data flows, the reverse of the direction passes read.
std::string describe_cycle(const PipelineConfig& config, const std::vector<CycleStep>& cycle) {
  std::string text = config.passes[cycle.front().pass].name;
  for (auto step = cycle.rbegin(); step != cycle.rend(); ++step) text += " -> " + config.passes[step->pass].name;
  return text;
}

void check_acyclic(const PipelineConfig& config) {
  const std::vector<int> order = dependency_order(config);
  if (order.size() == config.passes.size()) return;
  std::vector<bool> ordered(config.passes.size(), false);
  for (const int pass : order) ordered[pass] = true;
  const std::vector<CycleStep> cycle = find_cycle(config, ordered);
  throw ConfigError(cycle.front().read->location,
                    "input cycle: " + describe_cycle(config, cycle) + " (each pass's output feeds the next)");
}

}  // namespace

void check_wiring(const PipelineConfig& config) {
  for (const PassConfig& pass : config.passes) {
    for (const InputBinding& input : pass.inputs) check_binding(config, pass, input);
    check_required_inputs(pass);
    if (pass.base) check_base_inputs(pass);
  }
  check_acyclic(config);
  check_scales(config);
}

bool input_required(const SlotInfo& slot, const ParamValues& params) {
  return !slot.optional || condition_holds(slot.required_when, params);
}

}  // namespace aolab
