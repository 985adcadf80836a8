// `aolab view`: the pipeline rendered live in a window, with panels for its passes and timings,
// parameters, the image shown, the camera, and saving; hot reload of shaders, config and plugins.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gl/glfw_context.hpp"
#include "pipeline/live_pipeline.hpp"
#include "viewer/imgui_layer.hpp"
#include "viewer/orbit_camera.hpp"
#include "viewer/output_display.hpp"
#include "viewer/reference_job.hpp"
#include "viewer/timing_history.hpp"

namespace aolab {

struct ViewerOptions {
  int frames = 0;                                   // > 0: render this many frames, then exit
  std::optional<std::filesystem::path> screenshot;  // the window's PNG after the last frame
  std::filesystem::path out = "out";                // where "save config" and "screenshot" write
  std::string show = "final";                       // a DisplayChoice label
  std::vector<std::string> scene_choices;           // for the scene combo
};

class Viewer {
 public:
  Viewer(GlfwContext& window, LivePipeline& live, ViewerOptions options);
  int run();  // until the window closes, or options.frames have been rendered

 private:
  using Clock = std::chrono::steady_clock;

  void frame();
  void apply_file_changes();
  void pipeline_changed();  // new targets and passes: refresh what refers to them
  void results_changed();   // the images changed: the error and the reference's match are stale
  void handle_input(float seconds);
  void follow_camera_path();
  void set_camera(const CameraConfig& camera);
  void render_pipeline();
  static ReferenceSettings reference_settings(const PipelineConfig& config);
  void update_reference();
  void wait_for_reference();  // a scripted run shows the reference it asked for, not an older one
  bool reference_is_current() const;
  void measure_error();
  DisplayChoice shown_choice() const;
  Texture final_ao_texture() const;
  void draw_image();

  // Panels (viewer_panels.cpp)
  void draw_ui();
  void pipeline_panel();
  void parameter_panel();
  bool technique_combos(int pass);
  void output_panel();
  void camera_panel();
  void save_panel();
  void error_overlay();

  void rebuild(PipelineConfig config);  // a new pass graph: technique, base, scene
  void edit_params(const std::string& pass, ParamValues params, bool base);
  void save_config(const std::filesystem::path& file);
  void save_screenshot(const std::filesystem::path& folder);
  void write_window_png(const std::filesystem::path& file);
  void report(const std::string& message);  // terminal and status line
  int window_width() const;
  int window_height() const;

  GlfwContext& window_;
  LivePipeline& live_;
  ViewerOptions options_;
  ImGuiLayer imgui_;
  ProgramCache display_programs_;
  OutputDisplay display_;
  OrbitCamera camera_;
  TimingHistory timings_;
  std::vector<DisplayChoice> choices_;
  std::string shown_ = "final";
  bool ui_visible_ = true;
  bool f1_was_down_ = false;

  ReferenceJob reference_job_;
  std::optional<RunReference> reference_;
  UploadedImage reference_image_;
  std::filesystem::path requested_file_;  // the cache file of the reference last asked for
  bool reference_checked_ = false;        // whether the reference was matched to the current frame
  std::optional<ErrorStats> error_;
  Clock::time_point camera_moved_ = Clock::now();

  int path_ = -1;  // the camera path playing, or -1
  int path_frame_ = 0;
  bool path_playing_ = false;

  std::vector<std::string> errors_;  // shader or config errors, shown until the next good build
  std::string status_;
  char save_path_[512] = {};
  int frames_rendered_ = 0;
  Clock::time_point last_frame_ = Clock::now();
  std::vector<double> pipeline_ms_, display_ms_, ui_ms_;  // per frame, for the closing report
};

}  // namespace aolab
