#include <aolab/host.hpp>

#include "plugin/param_reads.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace aolab {

namespace {

int find_param(const PluginDescriptor& plugin, std::string_view id) {
  for (std::uint32_t i = 0; i < plugin.param_count; ++i)
    if (plugin.params[i].id == id) return static_cast<int>(i);
  return -1;
}

}  // namespace

int ParamValues::index_of(std::string_view id) const {
  const int index = find_param(*plugin, id);
  if (index < 0)
    throw std::out_of_range("plugin '" + std::string(plugin->id) + "' has no parameter '" + std::string(id) + "'");
  note_param_read(*plugin, id);
  return index;
}

bool ParamValues::has(std::string_view id) const { return find_param(*plugin, id) >= 0; }

std::string_view ParamValues::choice(std::string_view id) const {
  const int index = index_of(id);
  const ParamInfo& info = plugin->params[index];
  return info.choices[static_cast<std::uint32_t>(values[index].front())];
}

ParamValues ParamValues::defaults(const PluginDescriptor& plugin) {
  ParamValues result{&plugin, {}};
  for (std::uint32_t i = 0; i < plugin.param_count; ++i) {
    const ParamInfo& info = plugin.params[i];
    if (info.type == ParamType::FloatList)
      result.values.emplace_back(info.default_list, info.default_list + info.default_list_count);
    else
      result.values.push_back({info.default_value});
  }
  return result;
}

std::string param_define(const ParamValues& params, std::string_view id) {
  std::string name(id);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::toupper(c); });
  const int index = params.index_of(id);
  const ParamInfo& info = params.plugin->params[index];
  const double value = params.values[index].front();
  char text[64];
  if (info.type == ParamType::Float)
    std::snprintf(text, sizeof text, "%.9g", value);
  else
    std::snprintf(text, sizeof text, "%d", static_cast<int>(value));
  std::string literal = text;
  if (info.type == ParamType::Float && literal.find_first_of(".e") == std::string::npos) literal += ".0";
  return name + " " + literal;
}

const char* format_name(Format format) {
  switch (format) {
    case Format::R32F: return "r32f";
    case Format::R16F: return "r16f";
    case Format::RG16F: return "rg16f";
    case Format::RGBA8: return "rgba8";
    case Format::RGBA16F: return "rgba16f";
    case Format::RGBA32UI: return "rgba32ui";
    case Format::R32UI: return "r32ui";
  }
  return "unknown";
}

}  // namespace aolab
