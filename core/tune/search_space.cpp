#include "tune/search_space.hpp"

#include "io/config_values.hpp"
#include "io/did_you_mean.hpp"
#include "pipeline/descriptor_lookup.hpp"
#include "pipeline/technique_pass.hpp"

#include <algorithm>
#include <cmath>

namespace aolab {
namespace {

constexpr double kDecade = 10;
constexpr int kSignificantDigits = 4;  // tuned values read well and repeat exactly

double round_significant(double value) {
  if (value == 0 || !std::isfinite(value)) return value;
  const double scale = std::pow(10.0, kSignificantDigits - 1 - std::floor(std::log10(std::abs(value))));
  return std::round(value * scale) / scale;
}

const ParamValues& values_of(const PassConfig& pass, bool base) { return base ? pass.base->params : pass.params; }
ParamValues& values_of(PassConfig& pass, bool base) { return base ? pass.base->params : pass.params; }

// One coordinate per tunable value of a declared parameter: a list gives one per element.
void add_parameter(std::vector<TuneParameter>& out, const std::string& name, const PassConfig& pass, bool base,
                   int index) {
  const ParamValues& values = values_of(pass, base);
  const ParamInfo& info = params_of(*values.plugin)[static_cast<std::size_t>(index)];
  TuneParameter parameter{name, pass.name, base, index, 0, info.type, info.min, info.max, false, {}, info.default_value};
  if (info.type == ParamType::Enum) parameter.choices.assign(info.choices, info.choices + info.choice_count);
  if (info.type == ParamType::Bool) parameter.choices = {"false", "true"};
  parameter.log_scale = parameter.choices.empty() && info.min > 0 && info.max / info.min > kDecade;
  if (info.type != ParamType::FloatList) {
    out.push_back(parameter);
    return;
  }
  const std::size_t count = values.values[static_cast<std::size_t>(index)].size();
  for (std::size_t element = 0; element < count; ++element) {
    parameter.name = name + "." + std::to_string(element);
    parameter.element = static_cast<int>(element);
    if (info.default_list_count > 0)
      parameter.default_value = info.default_list[std::min<std::size_t>(element, info.default_list_count - 1)];
    out.push_back(parameter);
  }
}

// What tune searches unless --params names others: the parameters that shape the estimate. Cost
// parameters stay where the config sets them, so that a tune fits the technique at its cost.
bool searched_by_default(const ParamInfo& param) { return param.tunable && param.role != ParamRole::Cost; }

void add_defaults(std::vector<TuneParameter>& out, const std::string& prefix, const PassConfig& pass, bool base) {
  const std::span<const ParamInfo> declared = params_of(*values_of(pass, base).plugin);
  for (std::size_t i = 0; i < declared.size(); ++i)
    if (searched_by_default(declared[i])) add_parameter(out, prefix + declared[i].id, pass, base, static_cast<int>(i));
}

// Every name --params accepts, in the order the search space lists them.
struct NamedParameter {
  std::string name;
  const PassConfig* pass;
  bool base;
  int index;
};

const ParamInfo& declared(const NamedParameter& named) {
  return params_of(*values_of(*named.pass, named.base).plugin)[static_cast<std::size_t>(named.index)];
}

std::vector<NamedParameter> candidates(const PipelineConfig& config, int ao_pass) {
  std::vector<NamedParameter> named;
  const auto add = [&](const std::string& prefix, const PassConfig& pass, bool base) {
    const std::span<const ParamInfo> declared = params_of(*values_of(pass, base).plugin);
    for (std::size_t i = 0; i < declared.size(); ++i)
      named.push_back({prefix + declared[i].id, &pass, base, static_cast<int>(i)});
  };
  const PassConfig& technique = config.passes[static_cast<std::size_t>(ao_pass)];
  add("", technique, false);
  if (technique.base) add("base.", technique, true);
  for (const PassConfig& pass : config.passes) {
    if (&pass == &technique) continue;
    add(pass.name + ".", pass, false);
    if (pass.base) add(pass.name + ".base.", pass, true);
  }
  return named;
}

}  // namespace

double TuneParameter::value_at(double unit) const {
  unit = std::clamp(unit, 0.0, 1.0);
  const double count = static_cast<double>(choices.size());
  if (count > 0) return std::min(std::floor(unit * count), count - 1);
  const double value = log_scale ? std::exp(std::log(min) + unit * (std::log(max) - std::log(min)))
                                 : min + unit * (max - min);
  if (type == ParamType::Int) return std::clamp(std::round(value), min, max);
  return std::clamp(round_significant(value), min, max);
}

double TuneParameter::unit_of(double value) const {
  if (!choices.empty()) return (value + 0.5) / static_cast<double>(choices.size());
  if (max <= min) return 0;
  const double unit = log_scale ? (std::log(value) - std::log(min)) / (std::log(max) - std::log(min))
                                : (value - min) / (max - min);
  return std::clamp(unit, 0.0, 1.0);
}

SearchSpace::SearchSpace(const PipelineConfig& config, std::span<const std::string> requested,
                         const std::string& option) {
  const int ao_pass = technique_pass(config);
  if (ao_pass < 0)
    throw ConfigError({config.file.string(), 0, 0, {}},
                      "no pass runs an AO technique (a plugin declaring base_technique or wraps_base) to tune");
  const PassConfig& technique = config.passes[static_cast<std::size_t>(ao_pass)];
  if (requested.empty()) {
    add_defaults(parameters_, "", technique, false);
    if (technique.base) add_defaults(parameters_, "base.", technique, true);
    return;
  }
  const std::vector<NamedParameter> named = candidates(config, ao_pass);
  std::vector<std::string_view> names;
  for (const NamedParameter& candidate : named) names.emplace_back(candidate.name);
  for (const std::string& name : requested) {
    const auto found = std::find_if(named.begin(), named.end(), [&](const NamedParameter& c) { return c.name == name; });
    if (found == named.end())
      throw ConfigError({{}, 0, 0, option}, "no pass declares a parameter '" + name + "'" + did_you_mean(name, names) +
                                                "; the parameters are " + list_names(names));
    if (!declared(*found).tunable)
      throw ConfigError({{}, 0, 0, option}, "'" + name + "' is a choice of backend or precision, not a quality "
                                                "parameter: tune never searches it (set it with --set)");
    add_parameter(parameters_, found->name, *found->pass, found->base, found->index);
  }
}

std::vector<double> SearchSpace::unit_point(const PipelineConfig& config) const {
  std::vector<double> unit;
  for (const TuneParameter& parameter : parameters_) {
    const PassConfig& pass = config.passes[static_cast<std::size_t>(config.pass_index(parameter.pass))];
    const std::vector<double>& value = values_of(pass, parameter.base).values[static_cast<std::size_t>(parameter.index)];
    unit.push_back(parameter.unit_of(value[static_cast<std::size_t>(parameter.element)]));
  }
  return unit;
}

std::vector<double> SearchSpace::default_point() const {
  std::vector<double> unit;
  for (const TuneParameter& parameter : parameters_) unit.push_back(parameter.unit_of(parameter.default_value));
  return unit;
}

void SearchSpace::apply(std::span<const double> unit, PipelineConfig& config) const {
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    const TuneParameter& parameter = parameters_[i];
    PassConfig& pass = config.passes[static_cast<std::size_t>(config.pass_index(parameter.pass))];
    std::vector<double>& value = values_of(pass, parameter.base).values[static_cast<std::size_t>(parameter.index)];
    value[static_cast<std::size_t>(parameter.element)] = parameter.value_at(unit[i]);
  }
}

std::string SearchSpace::describe(std::span<const double> unit) const {
  std::string text;
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    const double value = parameters_[i].value_at(unit[i]);
    if (i) text += ' ';
    text += parameters_[i].name + "=";
    const std::vector<std::string>& choices = parameters_[i].choices;
    text += choices.empty() ? format_number(value) : choices[static_cast<std::size_t>(value)];
  }
  return text;
}

std::vector<std::pair<std::string, bool>> SearchSpace::touched_passes() const {
  std::vector<std::pair<std::string, bool>> passes;
  for (const TuneParameter& parameter : parameters_)
    if (std::find(passes.begin(), passes.end(), std::pair(parameter.pass, parameter.base)) == passes.end())
      passes.emplace_back(parameter.pass, parameter.base);
  return passes;
}

}  // namespace aolab
