// The viewer's panels: what each shows and which edit each control makes.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "pipeline/technique_pass.hpp"
#include "pipeline/technique_switch.hpp"
#include "scene/scene_loader.hpp"
#include "viewer/comparison_table.hpp"
#include "viewer/parameter_widgets.hpp"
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

void comparison_table(const char* id, const char* title, const std::vector<ComparisonRow>& rows) {
  if (!ImGui::BeginTable(id, 3, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame)) return;
  ImGui::TableSetupColumn(title);
  ImGui::TableSetupColumn("A");
  ImGui::TableSetupColumn("B");
  ImGui::TableHeadersRow();
  for (const ComparisonRow& row : rows) {
    ImGui::TableNextRow();
    for (const std::string* cell : {&row.label, &row.a, &row.b}) {
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(cell->c_str());
    }
  }
  ImGui::EndTable();
}

constexpr const char* kCompareViews[] = {"split", "A", "B", "A - B"};

// Drawn first among the windows (a callback at the end of the background list, after the divider):
// the panel's background colour as a clear, where ImGui would blend a textured quad into every pixel.
void clear_to_panel_background(const ImDrawList*, const ImDrawCmd* command) {
  const auto& panel = *static_cast<const std::optional<PixelRect>*>(command->UserCallbackData);
  if (!panel) return;
  const ImVec4 colour = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  const float opaque[4] = {colour.x, colour.y, colour.z, 1.0f};
  glScissor(panel->x0, panel->y0, panel->x1 - panel->x0, panel->y1 - panel->y0);  // the renderer's scissor test is on
  glClearNamedFramebufferfv(0, GL_COLOR, 0, opaque);
}

// The pixels a window at `pos` of `size` (ImGui's coordinates: y down) covers whole.
PixelRect covered_pixels(ImVec2 pos, ImVec2 size, int window_height) {
  return {static_cast<int>(std::ceil(pos.x)), window_height - static_cast<int>(std::floor(pos.y + size.y)),
          static_cast<int>(std::floor(pos.x + size.x)), window_height - static_cast<int>(std::ceil(pos.y))};
}

}  // namespace

void Viewer::draw_ui() {
  error_overlay();
  if (comparing() && compare_view_ == CompareView::Split) draw_divider();
  panel_.reset();
  if (!ui_visible_) return;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Once);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, static_cast<float>(window_height()) - 16.0f), ImGuiCond_Once);
  // Opaque, so that the image beneath need not be drawn; its background is cleared before the windows are
  // drawn (clear_to_panel_background), so it stays behind the error overlay.
  ImGui::SetNextWindowBgAlpha(0.0f);
  ImGui::Begin("aolab (F1 hides)", nullptr, ImGuiWindowFlags_NoBringToFrontOnFocus);
  if (!ImGui::IsWindowCollapsed()) panel_ = covered_pixels(ImGui::GetWindowPos(), ImGui::GetWindowSize(), window_height());
  if (ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) pipeline_panel();
  if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen))
    for (Side& side : sides_) parameter_panel(side);
  if (ImGui::CollapsingHeader("Output", ImGuiTreeNodeFlags_DefaultOpen)) output_panel();
  if (ImGui::CollapsingHeader("Compare", comparing() ? ImGuiTreeNodeFlags_DefaultOpen : 0)) compare_panel();
  if (ImGui::CollapsingHeader("Camera")) camera_panel();
  if (ImGui::CollapsingHeader("Save")) save_panel();
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
  ImGui::End();
  ImGui::GetBackgroundDrawList()->AddCallback(clear_to_panel_background, &panel_);
}

// A line down the window where A ends, with the names of both sides at its top.
void Viewer::draw_divider() {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float x = divider_ * static_cast<float>(window_width()), height = static_cast<float>(window_height());
  const ImU32 colour = IM_COL32(255, 210, 60, 255);
  draw->AddLine(ImVec2(x, 0.0f), ImVec2(x, height), colour, 2.0f);
  draw->AddRectFilled(ImVec2(x - 4.0f, height * 0.5f - 16.0f), ImVec2(x + 4.0f, height * 0.5f + 16.0f), colour, 2.0f);
  draw->AddText(ImVec2(x - 16.0f, 4.0f), colour, "A");
  draw->AddText(ImVec2(x + 8.0f, 4.0f), colour, "B");
}

void Viewer::pipeline_panel() {
  const PipelineConfig& config = live_.run().config();
  ImGui::TextWrapped("%s", window_.renderer().c_str());
  std::size_t target_bytes = 0;
  for (const Side& side : sides_) target_bytes += side.live->run().renderer().target_bytes();
  ImGui::Text("%dx%d, render targets %.1f MiB", config.width, config.height,
              static_cast<double>(target_bytes) / (1024.0 * 1024.0));
  if (float fraction = render_size_.fraction(); ImGui::SliderFloat("of the window", &fraction, 0.1f, 1.0f, "%.2f"))
    render_size_.set_fraction(fraction);
  if (const EnlargedFrame& enlarged = live_.run().renderer().enlarged_frame(); enlarged.has_band())
    ImGui::Text("rendered %dx%d with the guard band", enlarged.width, enlarged.height);
  const TimingHistory& timings = sides_.front().timings;
  ImGui::Text("frame %.1f ms, UI %.1f ms", last_or_zero(timings.frame_ms()), ui_ms_.empty() ? 0.0 : ui_ms_.back());
  plot("##frame", timings.frame_ms());
  if (comparing()) {
    comparison_table("##timings", "wall ms", timing_rows(sides_[0].timings, sides_[1].timings, shared_by_b()));
    return;
  }
  for (const TimingHistory::Series& pass : timings.passes()) {
    ImGui::Text("%-10s %-8s wall %6.2f ms  GL %6.2f ms", pass.name.c_str(), pass.plugin.c_str(),
                last_or_zero(pass.wall_ms), last_or_zero(pass.gl_ms));
    plot(("##" + pass.name).c_str(), pass.wall_ms);
  }
}

void Viewer::parameter_panel(Side& side) {
  const PipelineConfig& config = side.live->run().config();
  ImGui::PushID(side.live);
  if (comparing()) ImGui::TextDisabled("%s: %s", side.live == &live_ ? "A" : "B", config.file.filename().c_str());
  for (int i = 0; i < static_cast<int>(config.passes.size()); ++i) {
    const PassConfig& pass = config.passes[static_cast<std::size_t>(i)];
    ImGui::PushID(pass.name.c_str());
    const bool open = ImGui::TreeNodeEx(pass.name.c_str(), ImGuiTreeNodeFlags_DefaultOpen, "%s (%s)", pass.name.c_str(),
                                        pass.plugin.c_str());
    if (open && is_technique_pass(pass) && technique_combos(side, i)) {  // the pipeline was rebuilt: `pass` is gone
      ImGui::TreePop();
      ImGui::PopID();
      break;
    }
    if (open) {
      ParamValues params = pass.params;
      if (parameter_widgets(params)) edit_params(side, pass.name, std::move(params), false);
      if (pass.foveation) ImGui::Checkbox("fovea at the mouse", &fovea_at_mouse_);
      if (pass.base) {
        ImGui::Separator();
        ImGui::Text("base: %s", pass.base->plugin.c_str());
        ParamValues base = side.live->run().config().passes[static_cast<std::size_t>(i)].base->params;
        if (parameter_widgets(base)) edit_params(side, pass.name, std::move(base), true);
      }
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  ImGui::PopID();
}

bool Viewer::technique_combos(Side& side, int pass) {
  const PipelineConfig& config = side.live->run().config();
  const PassConfig& current = config.passes[static_cast<std::size_t>(pass)];
  const std::vector<const PluginDescriptor*> techniques = compatible_techniques(config, pass, side.live->plugins());
  const std::vector<std::string> names = ids_of(techniques);
  if (const int picked = combo("technique", names, index_of(names, current.plugin));
      picked >= 0 && names[picked] != current.plugin) {
    rebuild(side, with_technique(config, pass, *techniques[static_cast<std::size_t>(picked)], side.live->plugins()));
    return true;
  }
  if (!current.base) return false;
  const std::vector<const PluginDescriptor*> bases = compatible_bases(config, pass, side.live->plugins());
  const std::vector<std::string> base_names = ids_of(bases);
  if (const int picked = combo("base", base_names, index_of(base_names, current.base->plugin));
      picked >= 0 && base_names[picked] != current.base->plugin) {
    rebuild(side, with_base(config, pass, *bases[static_cast<std::size_t>(picked)]));
    return true;
  }
  return false;
}

void Viewer::output_panel() {
  std::vector<std::string> labels;
  for (const DisplayChoice& choice : sides_.front().choices) labels.push_back(choice.label);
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
  if (shown_ != kErrorChoice) return;
  if (comparing()) {
    comparison_table("##errors", "final AO", error_rows(sides_[0].error, sides_[1].error));
    ImGui::TextUnformatted("both against A's reference");
  } else if (const std::optional<ErrorStats>& error = sides_.front().error) {
    ImGui::Text("final AO: RMSE %.4f  SSIM %.3f  bias %+.4f", (*error)[kRmse], (*error)[kSsim], (*error)[kBias]);
  }
  ImGui::TextUnformatted("blue: too dark, red: too bright (full at 0.5)");
}

// B: another technique as A's AO pass, or another config file; and how the two are shown.
void Viewer::compare_panel() {
  if (comparing()) {
    int view = static_cast<int>(compare_view_);
    if (ImGui::Combo("view", &view, kCompareViews, IM_ARRAYSIZE(kCompareViews))) compare_view_ = static_cast<CompareView>(view);
    if (compare_view_ == CompareView::Split) ImGui::SliderFloat("divider", &divider_, 0.0f, 1.0f, "%.2f");
    if (compare_view_ == CompareView::Difference)
      ImGui::TextUnformatted("A - B: red where A is brighter, blue where darker (full at 0.5)");
    ImGui::Checkbox("share identical passes", &options_.share_passes);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("B takes A's outputs for each pass that computes the same (a G-buffer of the same\n"
                        "scene, camera and size) instead of drawing its own");
    if (ImGui::Button("stop comparing")) compare_with(nullptr);
    return;
  }
  const PipelineConfig& config = live_.run().config();
  if (const int pass = technique_pass(config); pass >= 0) {
    const std::vector<const PluginDescriptor*> techniques = compatible_techniques(config, pass, live_.plugins());
    if (const int picked = combo("with technique", ids_of(techniques), -1); picked >= 0)
      compare_with_technique(*techniques[static_cast<std::size_t>(picked)], pass);
  }
  ImGui::InputText("##compare file", compare_path_, sizeof(compare_path_));
  ImGui::SameLine();
  if (ImGui::Button("with config")) compare_with_file(compare_path_);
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
    for (Side& side : sides_) {
      PipelineConfig edited = side.live->run().config();
      edited.scene = config.scene;
      edited.camera = config.camera;
      rebuild(side, std::move(edited));
    }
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
