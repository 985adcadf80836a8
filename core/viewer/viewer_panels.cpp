// The viewer's panels: what each shows and which edit each control makes.
#include <imgui.h>

#include <algorithm>

#include "scene/scene_loader.hpp"
#include "viewer/parameter_widgets.hpp"
#include "viewer/technique_switch.hpp"
#include "viewer/viewer.hpp"

namespace aolab {

namespace {

constexpr float kPanelWidth = 400.0f;

float last_or_zero(const std::deque<float>& series) { return series.empty() ? 0.0f : series.back(); }

void plot(const char* id, const std::deque<float>& series) {
  const std::vector<float> values = plot_values(series);
  ImGui::PlotLines(id, values.data(), static_cast<int>(values.size()), 0, nullptr, 0.0f, FLT_MAX,
                   ImVec2(ImGui::GetContentRegionAvail().x, 32.0f));
}

// A combo over `names`; returns the index picked this frame, or -1.
int combo(const char* label, const std::vector<std::string>& names, int current) {
  int picked = -1;
  const char* preview = current >= 0 && current < static_cast<int>(names.size()) ? names[current].c_str() : "";
  if (ImGui::BeginCombo(label, preview)) {
    for (int i = 0; i < static_cast<int>(names.size()); ++i)
      if (ImGui::Selectable(names[i].c_str(), i == current)) picked = i;
    ImGui::EndCombo();
  }
  return picked;
}

std::vector<std::string> ids_of(const std::vector<const PluginDescriptor*>& plugins) {
  std::vector<std::string> ids;
  for (const PluginDescriptor* plugin : plugins) ids.emplace_back(plugin->id);
  return ids;
}

int index_of(const std::vector<std::string>& names, std::string_view name) {
  const auto found = std::find(names.begin(), names.end(), name);
  return found == names.end() ? -1 : static_cast<int>(found - names.begin());
}

}  // namespace

void Viewer::draw_ui() {
  error_overlay();
  if (!ui_visible_) return;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Once);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, static_cast<float>(window_height()) - 16.0f), ImGuiCond_Once);
  ImGui::Begin("aolab (F1 hides)");
  if (ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) pipeline_panel();
  if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) parameter_panel();
  if (ImGui::CollapsingHeader("Output", ImGuiTreeNodeFlags_DefaultOpen)) output_panel();
  if (ImGui::CollapsingHeader("Camera")) camera_panel();
  if (ImGui::CollapsingHeader("Save")) save_panel();
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
  ImGui::End();
}

void Viewer::pipeline_panel() {
  const PipelineConfig& config = live_.run().config();
  ImGui::TextWrapped("%s", window_.renderer().c_str());
  ImGui::Text("%dx%d, render targets %.1f MiB", config.width, config.height,
              static_cast<double>(live_.run().renderer().target_bytes()) / (1024.0 * 1024.0));
  if (const EnlargedFrame& enlarged = live_.run().renderer().enlarged_frame(); enlarged.has_band())
    ImGui::Text("rendered %dx%d with the guard band", enlarged.width, enlarged.height);
  ImGui::Text("frame %.1f ms, UI %.1f ms", last_or_zero(timings_.frame_ms()), ui_ms_.empty() ? 0.0 : ui_ms_.back());
  plot("##frame", timings_.frame_ms());
  for (const TimingHistory::Series& pass : timings_.passes()) {
    ImGui::Text("%-10s %-8s wall %6.2f ms  GL %6.2f ms", pass.name.c_str(), pass.plugin.c_str(),
                last_or_zero(pass.wall_ms), last_or_zero(pass.gl_ms));
    plot(("##" + pass.name).c_str(), pass.wall_ms);
  }
}

void Viewer::parameter_panel() {
  const PipelineConfig& config = live_.run().config();
  for (int i = 0; i < static_cast<int>(config.passes.size()); ++i) {
    const PassConfig& pass = config.passes[static_cast<std::size_t>(i)];
    ImGui::PushID(pass.name.c_str());
    const bool open = ImGui::TreeNodeEx(pass.name.c_str(), ImGuiTreeNodeFlags_DefaultOpen, "%s (%s)", pass.name.c_str(),
                                        pass.plugin.c_str());
    if (open && is_technique_pass(pass) && technique_combos(i)) {  // the pipeline was rebuilt: `pass` is gone
      ImGui::TreePop();
      ImGui::PopID();
      return;
    }
    if (open) {
      ParamValues params = pass.params;
      if (parameter_widgets(params)) edit_params(pass.name, std::move(params), false);
      if (pass.base) {
        ImGui::Separator();
        ImGui::Text("base: %s", pass.base->plugin.c_str());
        ParamValues base = live_.run().config().passes[static_cast<std::size_t>(i)].base->params;
        if (parameter_widgets(base)) edit_params(pass.name, std::move(base), true);
      }
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
}

bool Viewer::technique_combos(int pass) {
  const PipelineConfig& config = live_.run().config();
  const PassConfig& current = config.passes[static_cast<std::size_t>(pass)];
  const std::vector<const PluginDescriptor*> techniques = compatible_techniques(config, pass, live_.plugins());
  const std::vector<std::string> names = ids_of(techniques);
  if (const int picked = combo("technique", names, index_of(names, current.plugin));
      picked >= 0 && names[picked] != current.plugin) {
    rebuild(with_technique(config, pass, *techniques[static_cast<std::size_t>(picked)], live_.plugins()));
    return true;
  }
  if (!current.base) return false;
  const std::vector<const PluginDescriptor*> bases = compatible_bases(config, pass, live_.plugins());
  const std::vector<std::string> base_names = ids_of(bases);
  if (const int picked = combo("base", base_names, index_of(base_names, current.base->plugin));
      picked >= 0 && base_names[picked] != current.base->plugin) {
    rebuild(with_base(config, pass, *bases[static_cast<std::size_t>(picked)]));
    return true;
  }
  return false;
}

void Viewer::output_panel() {
  std::vector<std::string> labels;
  for (const DisplayChoice& choice : choices_) labels.push_back(choice.label);
  if (const int picked = combo("show", labels, index_of(labels, shown_)); picked >= 0) {
    shown_ = labels[static_cast<std::size_t>(picked)];
    reference_checked_ = false;
  }
  if (shown_ != kReferenceChoice && shown_ != kErrorChoice) return;
  const ReferenceSettings settings = reference_settings(live_.run().config());
  ImGui::Text("reference: %d rays of %.3g m, occlusion", settings.rays, settings.radius);
  if (reference_job_.running())
    ImGui::ProgressBar(reference_job_.progress(), ImVec2(-1, 0), "tracing");
  else if (!reference_)
    ImGui::TextUnformatted("waiting for the camera to rest");
  else if (!reference_is_current())
    ImGui::TextUnformatted("(for an earlier frame)");
  if (shown_ == kErrorChoice && error_)
    ImGui::Text("final AO: RMSE %.4f  SSIM %.3f  bias %+.4f\nblue: too dark, red: too bright (full at 0.5)",
                (*error_)[kRmse], (*error_)[kSsim], (*error_)[kBias]);
}

void Viewer::camera_panel() {
  const Scene& scene = live_.run().scene();
  std::vector<std::string> views;
  for (const Viewpoint& view : scene.views) views.push_back(view.name);
  if (const int picked = combo("view", views, -1); picked >= 0) {
    CameraConfig camera = live_.run().config().camera;
    const Pose& pose = scene.views[static_cast<std::size_t>(picked)].pose;
    camera.eye = pose.eye;
    camera.target = pose.target;
    camera.fov_y_deg = pose.fov_y_deg;
    path_playing_ = false;
    camera_.set_pose(camera);
    set_camera(camera);
  }
  std::vector<std::string> paths;
  for (const CameraPath& path : scene.paths) paths.push_back(path.name);
  if (const int picked = combo("path", paths, path_); picked >= 0) {
    path_ = picked;
    path_frame_ = 0;
  }
  if (path_ >= 0 && ImGui::Button(path_playing_ ? "pause" : "play")) path_playing_ = !path_playing_;
  const int scene_index = index_of(options_.scene_choices, live_.run().config().scene);
  if (const int picked = combo("scene", options_.scene_choices, scene_index); picked >= 0 && picked != scene_index) {
    PipelineConfig config = live_.run().config();
    config.scene = options_.scene_choices[static_cast<std::size_t>(picked)];
    if (const std::vector<Viewpoint> scene_views_found = scene_views(config.scene); !scene_views_found.empty()) {
      const Pose& pose = scene_views_found.front().pose;
      config.camera.eye = pose.eye;
      config.camera.target = pose.target;
      config.camera.fov_y_deg = pose.fov_y_deg;
    }
    path_ = -1;
    path_playing_ = false;
    rebuild(std::move(config));
    return;
  }
  const CameraConfig& pose = camera_.pose();
  ImGui::Text("eye    %.3f %.3f %.3f", pose.eye.x, pose.eye.y, pose.eye.z);
  ImGui::Text("target %.3f %.3f %.3f", pose.target.x, pose.target.y, pose.target.z);
  ImGui::TextWrapped("left drag orbits, middle or shift drag pans, the wheel dollies; W A S D Q E fly");
}

void Viewer::save_panel() {
  ImGui::InputText("file", save_path_, sizeof(save_path_));
  if (ImGui::Button("save config")) save_config(save_path_);
  ImGui::SameLine();
  if (ImGui::Button("screenshot")) save_screenshot(options_.out / "screenshot");
}

void Viewer::error_overlay() {
  if (errors_.empty()) return;
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->Size.x * 0.5f, viewport->Size.y - 8.0f), ImGuiCond_Always,
                          ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("errors", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
  for (const std::string& error : errors_) ImGui::TextUnformatted(error.c_str());
  ImGui::PopStyleColor();
  ImGui::TextUnformatted("the last good program keeps rendering");
  ImGui::End();
}

}  // namespace aolab
