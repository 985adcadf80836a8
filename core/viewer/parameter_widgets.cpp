#include "viewer/parameter_widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace aolab {

namespace {

// A range over more than two decades is dragged on a log scale, or its small end is unreachable.
ImGuiSliderFlags slider_flags(const ParamInfo& info) {
  const bool logarithmic = info.min > 0.0 && info.max / info.min > 100.0;
  return ImGuiSliderFlags_AlwaysClamp | (logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
}

std::string number_format(const ParamInfo& info, const char* digits) {
  const std::string unit = *info.unit ? std::string(" ") + info.unit : "";
  return digits + unit;
}

bool scalar_widget(const ParamInfo& info, std::vector<double>& value) {
  switch (info.type) {
    case ParamType::Float: {
      auto number = static_cast<float>(value.front());
      if (!ImGui::SliderFloat(info.label, &number, static_cast<float>(info.min), static_cast<float>(info.max),
                              number_format(info, "%.4g").c_str(), slider_flags(info)))
        return false;
      value.front() = number;
      return true;
    }
    case ParamType::Int: {
      int number = static_cast<int>(value.front());
      if (!ImGui::SliderInt(info.label, &number, static_cast<int>(info.min), static_cast<int>(info.max),
                            number_format(info, "%d").c_str(), slider_flags(info)))
        return false;
      value.front() = number;
      return true;
    }
    case ParamType::Bool: {
      bool flag = value.front() != 0.0;
      if (!ImGui::Checkbox(info.label, &flag)) return false;
      value.front() = flag ? 1.0 : 0.0;
      return true;
    }
    case ParamType::Enum: {
      int choice = static_cast<int>(value.front());
      if (!ImGui::Combo(info.label, &choice, info.choices, static_cast<int>(info.choice_count))) return false;
      value.front() = choice;
      return true;
    }
    case ParamType::FloatList:
      break;
  }
  return false;
}

bool list_widget(const ParamInfo& info, std::vector<double>& list) {
  bool changed = false;
  ImGui::TextUnformatted(info.label);
  for (std::size_t i = 0; i < list.size(); ++i) {
    auto element = static_cast<float>(list[i]);
    ImGui::PushID(static_cast<int>(i));
    char label[24];
    std::snprintf(label, sizeof label, "[%zu]", i);
    if (ImGui::SliderFloat(label, &element, static_cast<float>(info.min),
                           static_cast<float>(info.max), number_format(info, "%.3g").c_str(), slider_flags(info))) {
      list[i] = element;
      changed = true;
    }
    ImGui::PopID();
  }
  if (ImGui::SmallButton("+")) {
    list.push_back(list.empty() ? std::clamp(0.0, info.min, info.max) : list.back());
    changed = true;
  }
  ImGui::SameLine();
  if (list.size() > 1 && ImGui::SmallButton("-")) {
    list.pop_back();
    changed = true;
  }
  return changed;
}

std::vector<double> default_of(const ParamInfo& info) {
  if (info.type == ParamType::FloatList) return {info.default_list, info.default_list + info.default_list_count};
  return {info.default_value};
}

}  // namespace

bool parameter_widgets(ParamValues& params) {
  bool changed = false;
  for (std::uint32_t i = 0; i < params.plugin->param_count; ++i) {
    const ParamInfo& info = params.plugin->params[i];
    std::vector<double>& value = params.values[i];
    ImGui::PushID(info.id);
    const std::vector<double> fallback = default_of(info);
    ImGui::BeginDisabled(value == fallback);
    if (ImGui::SmallButton("R")) {
      value = fallback;
      changed = true;
    }
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("reset to the default");
    ImGui::SameLine();
    changed |= info.type == ParamType::FloatList ? list_widget(info, value) : scalar_widget(info, value);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (%s)", info.doc, info.id);
    ImGui::PopID();
  }
  return changed;
}

}  // namespace aolab
