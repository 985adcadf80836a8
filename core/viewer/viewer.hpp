// `aolab view`: the pipeline rendered live in a window, with panels for its passes and timings,
// parameters, the image shown, the camera, and saving; hot reload of shaders, config, plugins and
// scene; and a second pipeline beside the first (A/B), on the same camera.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl/glfw_context.hpp"
#include "pipeline/live_pipeline.hpp"
#include "viewer/imgui_layer.hpp"
#include "viewer/orbit_camera.hpp"
#include "viewer/output_display.hpp"
#include "viewer/pixel_rect.hpp"
#include "viewer/reference_job.hpp"
#include "viewer/render_size.hpp"
#include "viewer/timing_history.hpp"

struct ImGuiIO;

namespace aolab {

// What the window shows of a comparison: A left of the divider and B right of it, either alone, or
// A - B in the error view's colours.
enum class CompareView { Split, A, B, Difference };

// An option the pipeline cannot honour (a --show of an image it does not make): the command
// line's mistake, which the command reports as one.
struct ViewerOptionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ViewerOptions {
  int frames = 0;                                   // > 0: render this many frames, then exit
  std::optional<std::filesystem::path> screenshot;  // the window's PNG after the last frame
  std::filesystem::path out = "out";                // where "save config" and "screenshot" write
  std::string show = "final";                       // a DisplayChoice label
  CompareView compare_view = CompareView::Split;
  bool share_passes = true;  // B takes A's outputs for the passes that compute the same (Renderer::render_frame)
  std::vector<std::string> scene_choices;           // for the scene combo
  // A config file read with the command line's options (--size, --scene, --set): what the panel's
  // "compare with" loads.
  std::function<PipelineConfig(const std::filesystem::path&, const PluginRegistry&)> load_config;
};



class Viewer {
 public:
  // `compared`, when given, is B: shown beside `live` (A) from the first frame.
  Viewer(GlfwContext& window, LivePipeline& live, ViewerOptions options, std::unique_ptr<LivePipeline> compared = {});
  int run();  // until the window closes, or options.frames have been rendered
  void frame();  // one frame: what run() repeats
  // The window's PNG, final.png, every pass output, camera.json and timings.json of A (and of B in
  // FOLDER/B/): the panel's "screenshot".
  void save_screenshot(const std::filesystem::path& folder);

 private:
  using Clock = std::chrono::steady_clock;

  // One pipeline the window shows: A, or B of a comparison.
  struct Side {
    LivePipeline* live;
    std::vector<DisplayChoice> choices;
    TimingHistory timings;
    std::optional<ErrorStats> error;
    std::vector<double> pipeline_ms;  // per frame, for the closing report
  };

  bool comparing() const { return sides_.size() == 2; }
  void compare_with(std::unique_ptr<LivePipeline> compared);  // nullptr: stop comparing
  void start_comparison(LivePipeline::ConfigLoader load_b, const std::string& what);  // reports failures
  void compare_with_technique(const PluginDescriptor& technique, int pass);
  void compare_with_file(const std::filesystem::path& file);
  void apply_file_changes();
  void pipeline_changed(Side& side);  // new targets and passes: refresh what refers to them
  void results_changed();             // the images changed: the errors and the reference's match are stale
  void follow_window_size();
  void handle_input(float seconds);
  bool drag_divider(const ImGuiIO& io);
  void follow_mouse_with_fovea(const ImGuiIO& io);
  void follow_camera_path();
  void set_camera(const CameraConfig& camera);
  void render_pipelines();
  const Renderer* shared_with(const Side& side);  // what `side` renders sharing passes with, or nullptr
  std::vector<std::string> shared_by_b() const;   // the passes B took from A in the last frame
  static ReferenceSettings reference_settings(const PipelineConfig& config);
  void update_reference();
  void wait_for_reference();  // a scripted run shows the reference it asked for, not an older one
  bool reference_is_current() const;
  void measure_errors();
  DisplayChoice shown_choice(const Side& side) const;
  static Texture final_ao_texture(const Side& side);
  void draw_images(const std::vector<PixelRect>& region);  // the image shown, within `region` alone
  void draw_image(const Side& side, const PixelRect& column, const std::vector<PixelRect>& region);
  void draw_difference(const std::vector<PixelRect>& region);
  void draw_uncovered(const std::optional<PixelRect>& covered, int changes_before);
  void print_closing_report() const;

  // Panels (viewer_panels.cpp)
  void draw_ui();
  void draw_divider();
  void pipeline_panel();
  void comparison_tables();
  void parameter_panel(Side& side);
  bool technique_combos(Side& side, int pass);
  void compare_panel();
  void output_panel();
  void camera_panel();
  void save_panel();
  void error_overlay();

  void rebuild(Side& side, PipelineConfig config);  // a new pass graph: technique, base, scene, size
  void edit_params(Side& side, const std::string& pass, ParamValues params, bool base);
  void save_config(const std::filesystem::path& file);
  void write_window_png(const std::filesystem::path& file);
  void report(const std::string& message);  // terminal and status line
  int window_width() const;
  int window_height() const;
  PixelRect window_rect() const;

  GlfwContext& window_;
  LivePipeline& live_;
  ViewerOptions options_;
  std::unique_ptr<LivePipeline> compared_;
  std::vector<Side> sides_;  // A, then B while comparing
  CompareView compare_view_ = CompareView::Split;
  float divider_ = 0.5f;  // where A ends, as a fraction of the window's width
  bool dragging_divider_ = false;
  RenderSize render_size_;
  ImGuiLayer imgui_;
  ProgramCache display_programs_;
  OutputDisplay display_;
  OrbitCamera camera_;
  std::string shown_ = "final";
  bool ui_visible_ = true;
  bool f1_was_down_ = false;
  bool fovea_at_mouse_ = false;  // foveated passes look where the mouse points
  std::optional<PixelRect> panel_;  // the opaque panel's pixels as last laid out: the image need not fill them
  int pipelines_changed_ = 0;       // counts the changes that may replace the textures the image is drawn from

  ReferenceJob reference_job_;
  std::optional<RunReference> reference_;
  UploadedImage reference_image_;
  std::filesystem::path requested_file_;  // the cache file of the reference last asked for
  bool reference_checked_ = false;        // whether the reference was matched to the current frame
  Clock::time_point camera_moved_ = Clock::now();

  int path_ = -1;  // the camera path playing, or -1
  int path_frame_ = 0;
  bool path_playing_ = false;

  std::vector<std::string> errors_;  // shader or config errors, shown until the next good build
  std::string status_;
  char save_path_[512] = {};
  char compare_path_[512] = {};
  int frames_rendered_ = 0;
  Clock::time_point last_frame_ = Clock::now();
  std::vector<double> display_ms_, ui_ms_;  // per frame, for the closing report
};

}  // namespace aolab
