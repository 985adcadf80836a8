#include "viewer/viewer.hpp"

#include "gl/readback.hpp"
#include "image/image.hpp"
#include "pipeline/config_writer.hpp"
#include "pipeline/run_report.hpp"
#include "pipeline/technique_switch.hpp"
#include "reference/run_accuracy.hpp"
#include "viewer/comparison_table.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <thread>

namespace aolab {

namespace {

constexpr auto kCameraSettle = std::chrono::milliseconds(300);  // idle time before a reference is traced

double milliseconds(std::chrono::steady_clock::duration duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

// Runs `draw` once for each part of `region` within `column`, with the scissor box on that part.
void draw_within(const std::vector<PixelRect>& region, const PixelRect& column, const std::function<void()>& draw) {
  glEnable(GL_SCISSOR_TEST);
  for (const PixelRect& rect : region)
    if (const PixelRect part = intersection(rect, column); !part.empty()) {
      glScissor(part.x0, part.y0, part.x1 - part.x0, part.y1 - part.y0);
      draw();
    }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace

// Occlusion at the AO pass's radius, as `aolab reference` traces by default.
ReferenceSettings Viewer::reference_settings(const PipelineConfig& config) {
  ReferenceSettings settings;
  settings.radius = ao_radius(config).value_or(settings.radius);
  return settings;
}

Viewer::Viewer(GlfwContext& window, LivePipeline& live, ViewerOptions options, std::unique_ptr<LivePipeline> compared)
    : window_(window),
      live_(live),
      options_(std::move(options)),
      sides_{Side{&live, {}, {}, {}, {}}},
      render_size_({live.run().config().width, live.run().config().height}),
      imgui_(window.window()),
      display_programs_(ShaderSearchPath::standard()),
      display_(display_programs_),
      camera_(live.run().config().camera) {
  glfwSetInputMode(window.window(), GLFW_STICKY_KEYS, GLFW_TRUE);  // a tap between two slow frames still counts
  compare_with(std::move(compared));
  render_pipelines();  // a first frame, so that the images passes inspect are known
  for (Side& side : sides_) side.pipeline_ms.clear();
  const std::vector<DisplayChoice>& choices = sides_.front().choices;
  if (std::none_of(choices.begin(), choices.end(), [&](const DisplayChoice& c) { return c.label == options_.show; })) {
    std::string labels;
    for (const DisplayChoice& choice : choices) labels += (labels.empty() ? "" : ", ") + choice.label;
    throw ViewerOptionError("--show " + options_.show + ": this pipeline shows " + labels);
  }
  shown_ = options_.show;
  compare_view_ = options_.compare_view;
  const std::string default_save = (options_.out / "view.yaml").string();
  std::strncpy(save_path_, default_save.c_str(), sizeof(save_path_) - 1);
}

// B renders A's camera at A's size.
void Viewer::compare_with(std::unique_ptr<LivePipeline> compared) {
  if (compared) {
    PipelineConfig config = compared->run().config();
    config.width = live_.run().config().width;
    config.height = live_.run().config().height;
    config.camera = live_.run().config().camera;
    compared->set_config(std::move(config));
  }
  sides_.resize(1);
  ++pipelines_changed_;
  compared_ = std::move(compared);
  if (!compared_) return;
  sides_.push_back(Side{compared_.get(), display_choices(compared_->run().renderer()), {}, {}, {}});
  results_changed();
}

void Viewer::start_comparison(LivePipeline::ConfigLoader load_b, const std::string& what) {
  try {
    compare_with(std::make_unique<LivePipeline>(live_.plugins(), std::move(load_b)));
    report("comparing with " + what);
  } catch (const std::exception& error) {
    report(std::string("cannot compare: ") + error.what());
  }
}

// B is A's config file, read again as it changes, with `technique` as pass `pass`.
void Viewer::compare_with_technique(const PluginDescriptor& technique, int pass) {
  const std::string id = technique.id;
  start_comparison(
      [load = options_.load_config, file = live_.run().config().file, id, pass](const PluginRegistry& plugins) {
        const PluginDescriptor* plugin = plugins.find(id);
        if (!plugin) throw std::runtime_error("plugin '" + id + "' is no longer loaded");
        return with_technique(load(file, plugins), pass, *plugin, plugins);
      },
      id);
}

void Viewer::compare_with_file(const std::filesystem::path& file) {
  start_comparison([load = options_.load_config, file](const PluginRegistry& plugins) { return load(file, plugins); },
                   file.string());
}

int Viewer::run() {
  while (!window_.should_close()) {
    frame();
    if (options_.frames > 0 && frames_rendered_ >= options_.frames) break;
  }
  if (options_.frames > 0) print_closing_report();
  return 0;
}

void Viewer::print_closing_report() const {
  double pipelines = 0;
  for (const Side& side : sides_) pipelines += median(side.pipeline_ms);
  const double display = median(display_ms_), ui = median(ui_ms_);
  const PipelineConfig& config = live_.run().config();
  std::cout << std::fixed << std::setprecision(2) << "aolab view: " << frames_rendered_ << " frames at "
            << config.width << "x" << config.height << " (" << window_.renderer() << "), medians: pipeline"
            << (comparing() ? "s A+B " : " ") << pipelines << " ms, display " << display << " ms, UI " << ui
            << " ms (UI " << 100.0 * ui / (pipelines + display + ui) << " %, UI and display "
            << 100.0 * (display + ui) / (pipelines + display + ui) << " % of the frame)\n";
  if (comparing()) {
    for (const ComparisonRow& row : timing_rows(sides_[0].timings, sides_[1].timings, shared_by_b()))
      std::cout << "aolab view: " << row.label << " ms: A " << row.a << ", B " << row.b << "\n";
    if (sides_[0].error || sides_[1].error)
      for (const ComparisonRow& row : error_rows(sides_[0].error, sides_[1].error))
        std::cout << "aolab view: final AO against the reference, " << row.label << ": A " << row.a << ", B " << row.b
                  << "\n";
  } else if (const std::optional<ErrorStats>& error = sides_.front().error) {
    std::cout << std::setprecision(4) << "aolab view: final AO against the reference: RMSE " << (*error)[kRmse]
              << ", SSIM " << (*error)[kSsim] << ", bias " << (*error)[kBias] << "\n";
  }
}

void Viewer::frame() {
  const Clock::time_point start = Clock::now();
  const float seconds = frames_rendered_ == 0 ? 0.0f : static_cast<float>(milliseconds(start - last_frame_) * 1e-3);
  last_frame_ = start;
  apply_file_changes();
  follow_window_size();

  const Clock::time_point ui_start = Clock::now();
  imgui_.begin_frame();
  double ui_ms = milliseconds(Clock::now() - ui_start);
  handle_input(seconds);
  follow_camera_path();
  render_pipelines();
  update_reference();
  if (frames_rendered_ + 1 == options_.frames) wait_for_reference();
  measure_errors();

  // The panel laid out last frame is opaque and covers the image again, unless it moves this frame.
  const std::optional<PixelRect> covered = panel_;
  const Clock::time_point display_start = Clock::now();
  draw_images(covered ? subtract(window_rect(), *covered) : std::vector<PixelRect>{window_rect()});
  glFinish();
  display_ms_.push_back(milliseconds(Clock::now() - display_start));

  const Clock::time_point draw_start = Clock::now();
  const int changes_before_ui = pipelines_changed_;
  draw_ui();
  draw_uncovered(covered, changes_before_ui);
  imgui_.end_frame();
  glFinish();
  ui_ms += milliseconds(Clock::now() - draw_start);
  ui_ms_.push_back(ui_ms);

  ++frames_rendered_;
  if (options_.screenshot && frames_rendered_ == options_.frames) write_window_png(*options_.screenshot);
  window_.swap_buffers();
}

void Viewer::apply_file_changes() {
  for (Side& side : sides_) {
    const LivePipeline::Update update = side.live->poll(std::chrono::milliseconds(0));
    for (const std::filesystem::path& file : update.changed) report("changed " + file.string());
    for (const std::string& edit : update.dropped_edits) report("the reloaded file overrides the edit of " + edit);
    for (const std::string& error : update.errors) std::cerr << error << "\n";
    if (!update.errors.empty())
      errors_ = update.errors;
    else if (update.rebuilt)
      errors_.clear();
    if (update.rebuilt) pipeline_changed(side);
  }
}

// A's camera is the window's; B follows it.
void Viewer::pipeline_changed(Side& side) {
  ++pipelines_changed_;
  if (side.live == &live_)
    set_camera(live_.run().config().camera);
  else
    side.live->run().set_camera(camera_.pose());
  camera_.set_pose(live_.run().config().camera);
  results_changed();
}

void Viewer::results_changed() {
  for (Side& side : sides_) side.error.reset();
  reference_checked_ = false;
}

// Both pipelines render at the window's size (or its fraction) once a resize has settled.
void Viewer::follow_window_size() {
  const std::optional<glm::ivec2> size = render_size_.update({window_width(), window_height()}, Clock::now());
  if (!size) return;
  for (Side& side : sides_) {
    PipelineConfig config = side.live->run().config();
    config.width = size->x;
    config.height = size->y;
    rebuild(side, std::move(config));
  }
}

void Viewer::handle_input(float seconds) {
  const ImGuiIO& io = ImGui::GetIO();
  GLFWwindow* window = window_.window();
  const bool f1_down = glfwGetKey(window, GLFW_KEY_F1) == GLFW_PRESS;
  if (f1_down && !f1_was_down_) ui_visible_ = !ui_visible_;
  f1_was_down_ = f1_down;

  bool moved = false;
  const glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
  if (!io.WantCaptureMouse && !drag_divider(io)) {
    const bool dragging = delta != glm::vec2(0.0f);
    if (dragging && (io.MouseDown[2] || (io.MouseDown[0] && io.KeyShift))) {
      camera_.pan(delta, static_cast<float>(window_height()));
      moved = true;
    } else if (dragging && io.MouseDown[0]) {
      camera_.orbit(delta);
      moved = true;
    }
    if (io.MouseWheel != 0.0f) {
      camera_.dolly(io.MouseWheel);
      moved = true;
    }
  }
  if (fovea_at_mouse_ && !io.WantCaptureMouse) follow_mouse_with_fovea(io);
  if (!io.WantCaptureKeyboard) {
    const auto axis = [&](int positive, int negative) {
      return static_cast<float>(glfwGetKey(window, positive) == GLFW_PRESS) -
             static_cast<float>(glfwGetKey(window, negative) == GLFW_PRESS);
    };
    const glm::vec3 direction(axis(GLFW_KEY_D, GLFW_KEY_A), axis(GLFW_KEY_E, GLFW_KEY_Q), axis(GLFW_KEY_W, GLFW_KEY_S));
    if (direction != glm::vec3(0.0f)) {
      camera_.fly(direction * camera_.fly_speed() * seconds);
      moved = true;
    }
  }
  if (moved) {
    path_playing_ = false;
    set_camera(camera_.pose());
  }
}

// A press within a few pixels of the divider drags it, until the button is released.
bool Viewer::drag_divider(const ImGuiIO& io) {
  constexpr float kGrab = 6.0f;
  if (!comparing() || compare_view_ != CompareView::Split) return false;
  const float width = static_cast<float>(window_width());
  if (io.MouseClicked[0] && std::abs(io.MousePos.x - divider_ * width) <= kGrab) dragging_divider_ = true;
  if (!io.MouseDown[0]) dragging_divider_ = false;
  if (dragging_divider_) divider_ = std::clamp(io.MousePos.x / width, 0.0f, 1.0f);
  return dragging_divider_;
}

// The image fills the window, so the mouse's place in the window is its place in the frame (y up).
void Viewer::follow_mouse_with_fovea(const ImGuiIO& io) {
  if (io.MouseDelta.x == 0.0f && io.MouseDelta.y == 0.0f) return;
  const glm::vec2 center = glm::clamp(
      glm::vec2(io.MousePos.x / static_cast<float>(window_width()), 1.0f - io.MousePos.y / static_cast<float>(window_height())),
      0.0f, 1.0f);
  for (Side& side : sides_) side.live->run().set_foveation_center(center);
  results_changed();
}

void Viewer::follow_camera_path() {
  const std::vector<CameraPath>& paths = live_.run().scene().paths;
  if (!path_playing_ || path_ < 0 || path_ >= static_cast<int>(paths.size())) return;
  const CameraPath& path = paths[static_cast<std::size_t>(path_)];
  path_frame_ %= path.frames;
  const Pose pose = path.at(path_frame_++);
  CameraConfig camera = live_.run().config().camera;
  camera.eye = pose.eye;
  camera.target = pose.target;
  camera.fov_y_deg = pose.fov_y_deg;
  camera_.set_pose(camera);
  set_camera(camera);
}

void Viewer::set_camera(const CameraConfig& camera) {
  for (Side& side : sides_) side.live->run().set_camera(camera);
  camera_moved_ = Clock::now();
  results_changed();
}

// B renders after A, so that it can take A's outputs.
void Viewer::render_pipelines() {
  for (Side& side : sides_) {
    Renderer& renderer = side.live->run().renderer();
    renderer.render_frame(shared_with(side));
    side.pipeline_ms.push_back(renderer.timings().frame_ms.back());
    side.timings.add(renderer.timings());
    side.choices = display_choices(renderer);
  }
}

const Renderer* Viewer::shared_with(const Side& side) {
  if (side.live == &live_ || !options_.share_passes) return nullptr;
  return &live_.run().renderer();
}

std::vector<std::string> Viewer::shared_by_b() const {
  return comparing() ? sides_[1].live->run().renderer().shared_passes() : std::vector<std::string>{};
}

void Viewer::update_reference() {
  if (std::optional<RunReference> result = reference_job_.take_result()) {
    reference_ = std::move(*result);
    reference_image_.upload(reference_->visibility);
    for (Side& side : sides_) side.error.reset();
  }
  if (std::optional<std::string> error = reference_job_.take_error()) report("reference: " + *error);
  const bool wanted = shown_ == kReferenceChoice || shown_ == kErrorChoice;
  const bool settling = options_.frames == 0 && Clock::now() - camera_moved_ < kCameraSettle;
  if (!wanted || reference_checked_ || settling) return;
  reference_checked_ = true;
  ReferenceRequest request =
      reference_request(live_.run(), reference_settings(live_.run().config()), reference_cache_dir());
  if (reference_ && request.cache_file == reference_->cache_file) return;
  if (request.cache_file == requested_file_ && reference_job_.running()) return;
  requested_file_ = request.cache_file;
  reference_job_.start(std::move(request));
}

void Viewer::wait_for_reference() {
  while (reference_job_.running()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  update_reference();
}

bool Viewer::reference_is_current() const {
  return reference_ && reference_checked_ && reference_->cache_file == requested_file_;
}

// Each pipeline's final AO against the one reference, traced at A's radius.
void Viewer::measure_errors() {
  if (shown_ != kErrorChoice || !reference_is_current()) return;
  const Image& reference = reference_->visibility;
  for (Side& side : sides_) {
    if (side.error) continue;
    const std::vector<AoImage> images = ao_images(side.live->run());
    if (!images.empty())
      side.error = compare_ao(reference, images.back().visibility, geometry_mask(reference), &reference_->depth).all;
  }
}

DisplayChoice Viewer::shown_choice(const Side& side) const {
  for (const DisplayChoice& choice : side.choices)
    if (choice.label == shown_) return choice;
  return side.choices.front();
}

void Viewer::draw_images(const std::vector<PixelRect>& region) {
  const PixelRect window = window_rect();
  if (!comparing() || compare_view_ == CompareView::A) {
    draw_image(sides_[0], window, region);
  } else if (compare_view_ == CompareView::B) {
    draw_image(sides_[1], window, region);
  } else if (compare_view_ == CompareView::Difference) {
    draw_difference(region);
  } else {
    const int divider = static_cast<int>(std::lround(divider_ * static_cast<float>(window.x1)));
    draw_image(sides_[0], {0, 0, divider, window.y1}, region);
    draw_image(sides_[1], {divider, 0, window.x1, window.y1}, region);
  }
}

// The image shown, filling the window, drawn into `column` alone.
void Viewer::draw_image(const Side& side, const PixelRect& column, const std::vector<PixelRect>& region) {
  DisplayChoice choice = shown_choice(side);
  PipelineRun& run = side.live->run();
  if (choice.inspected) {
    choice.texture = run.renderer().inspected(choice.label);
    if (!choice.texture) choice = side.choices.front();  // copied from the next frame on
  } else if (choice.label == kReferenceChoice || choice.label == kErrorChoice) {
    if (!reference_)
      choice = side.choices.front();  // until the first reference arrives
    else if (choice.label == kReferenceChoice)
      choice.texture = reference_image_.texture();
    else
      choice.texture = final_ao_texture(side);
  }
  // The reference is of the visible frame; every other image covers the guard band too.
  const glm::vec2 band = choice.label == kReferenceChoice ? glm::vec2(0.0f) : run.renderer().enlarged_frame().band_fraction();
  draw_within(region, column, [&] {
    display_.draw(choice, run.renderer().camera(), window_width(), window_height(), band,
                  {reference_image_.texture(), glm::vec2(0.0f)});
  });
}

// A - B of the image shown (of the final AO images for the reference and the error).
void Viewer::draw_difference(const std::vector<PixelRect>& region) {
  const auto compared = [&](const Side& side) {
    DisplayChoice choice = shown_choice(side);
    if (choice.label == kReferenceChoice || choice.label == kErrorChoice) choice.texture = final_ao_texture(side);
    if (choice.inspected) choice.texture = side.live->run().renderer().inspected(choice.label);
    return choice;
  };
  DisplayChoice a = compared(sides_[0]);
  const DisplayChoice b = compared(sides_[1]);
  if (!a.texture || !b.texture) return;
  a.mode = DisplayMode::Difference;
  const Renderer& renderer = live_.run().renderer();
  draw_within(region, window_rect(), [&] {
    display_.draw(a, renderer.camera(), window_width(), window_height(), renderer.enlarged_frame().band_fraction(),
                  {b.texture, sides_[1].live->run().renderer().enlarged_frame().band_fraction()});
  });
}

// Where the panel covered the image last frame and no longer does (it moved, shrank or was hidden
// this frame). A control that changed a pipeline this frame may have replaced the textures the
// image is drawn from, and the new ones hold no image until the next frame: black there.
void Viewer::draw_uncovered(const std::optional<PixelRect>& covered, int changes_before) {
  if (!covered) return;
  const std::vector<PixelRect> uncovered = panel_ ? subtract(*covered, *panel_) : std::vector<PixelRect>{*covered};
  if (uncovered.empty()) return;
  if (pipelines_changed_ == changes_before) {
    draw_images(uncovered);
    return;
  }
  constexpr float kBlack[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  draw_within(uncovered, window_rect(), [&] { glClearNamedFramebufferfv(0, GL_COLOR, 0, kBlack); });
}

Texture Viewer::final_ao_texture(const Side& side) {
  Texture found;
  for (const DisplayChoice& choice : side.choices)
    if (choice.mode == DisplayMode::Visibility && choice.label.ends_with(".ao")) found = choice.texture;
  return found;
}

void Viewer::rebuild(Side& side, PipelineConfig config) {
  try {
    side.live->set_config(std::move(config));
    errors_.clear();
    pipeline_changed(side);
  } catch (const std::exception& error) {
    report(error.what());
    errors_ = {error.what()};
  }
}

void Viewer::edit_params(Side& side, const std::string& pass, ParamValues params, bool base) {
  try {
    side.live->run().set_params(pass, std::move(params), base);
    ++pipelines_changed_;
    errors_.clear();
    results_changed();
  } catch (const std::exception& error) {
    report(error.what());
    errors_ = {error.what()};
  }
}

void Viewer::save_config(const std::filesystem::path& file) {
  try {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    write_pipeline_yaml(file, live_.run().config());
    report("saved " + file.string());
  } catch (const std::exception& error) {
    report(std::string("cannot save the config: ") + error.what());
  }
}

void Viewer::save_screenshot(const std::filesystem::path& folder) {
  try {
    std::filesystem::create_directories(folder);
    write_window_png(folder / "window.png");
    for (const Side& side : sides_) {
      const std::filesystem::path side_folder = side.live == &live_ ? folder : folder / "B";
      std::filesystem::create_directories(side_folder);
      PipelineRun& run = side.live->run();
      write_final_png(side_folder / "final.png", run);
      dump_outputs(side_folder, run);
      write_camera_json(side_folder / "camera.json", run);
      run.renderer().render_frame(shared_with(side));  // the history took the last frame's timings: one more, for timings.json
      run.renderer().wait_for_timers();
      write_timings_json(side_folder / "timings.json", run, RunSummary{window_.renderer(), 0});
    }
    report("wrote " + (folder / "window.png").string() + " and every pass output");
  } catch (const std::exception& error) {
    report(std::string("cannot write the screenshot: ") + error.what());
  }
}

// The back buffer as the frame left it, UI included, before it is swapped.
void Viewer::write_window_png(const std::filesystem::path& file) {
  const int width = window_width(), height = window_height();
  std::vector<unsigned char> bytes(static_cast<std::size_t>(width) * height * 3);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
  Image image{width, height, 3, std::vector<float>(bytes.size())};
  for (std::size_t i = 0; i < bytes.size(); ++i) image.pixels[i] = static_cast<float>(bytes[i]) / 255.0f;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  write_png(file, image);
}

void Viewer::report(const std::string& message) {
  std::cerr << "aolab view: " << message << "\n";
  status_ = message;
}

int Viewer::window_width() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_.window(), &width, &height);
  return std::max(width, 1);
}

PixelRect Viewer::window_rect() const { return {0, 0, window_width(), window_height()}; }

int Viewer::window_height() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_.window(), &width, &height);
  return std::max(height, 1);
}

}  // namespace aolab
