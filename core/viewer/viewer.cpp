#include "viewer/viewer.hpp"

#include "cli/usage_error.hpp"
#include "gl/readback.hpp"
#include "image/image.hpp"
#include "pipeline/config_writer.hpp"
#include "pipeline/run_report.hpp"
#include "reference/run_accuracy.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <thread>

namespace aolab {

namespace {

constexpr auto kCameraSettle = std::chrono::milliseconds(300);  // idle time before a reference is traced

double milliseconds(std::chrono::steady_clock::duration duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

}  // namespace

// Occlusion at the AO pass's radius, as `aolab reference` traces by default.
ReferenceSettings Viewer::reference_settings(const PipelineConfig& config) {
  ReferenceSettings settings;
  settings.radius = ao_radius(config).value_or(settings.radius);
  return settings;
}

Viewer::Viewer(GlfwContext& window, LivePipeline& live, ViewerOptions options)
    : window_(window),
      live_(live),
      options_(std::move(options)),
      imgui_(window.window()),
      display_programs_(ShaderSearchPath::standard()),
      display_(display_programs_),
      camera_(live.run().config().camera) {
  glfwSetInputMode(window.window(), GLFW_STICKY_KEYS, GLFW_TRUE);  // a tap between two slow frames still counts
  render_pipeline();  // a first frame, so that the images passes inspect are known
  pipeline_ms_.clear();
  choices_ = display_choices(live_.run().renderer());
  if (std::none_of(choices_.begin(), choices_.end(),
                   [&](const DisplayChoice& c) { return c.label == options_.show; })) {
    std::string labels;
    for (const DisplayChoice& choice : choices_) labels += (labels.empty() ? "" : ", ") + choice.label;
    throw UsageError("--show " + options_.show + ": this pipeline shows " + labels);
  }
  shown_ = options_.show;
  const std::string default_save = (options_.out / "view.yaml").string();
  std::strncpy(save_path_, default_save.c_str(), sizeof(save_path_) - 1);
}

int Viewer::run() {
  while (!window_.should_close()) {
    frame();
    if (options_.frames > 0 && frames_rendered_ >= options_.frames) break;
  }
  if (options_.frames > 0) {
    const double pipeline = median(pipeline_ms_), display = median(display_ms_), ui = median(ui_ms_);
    std::cout << std::fixed << std::setprecision(2) << "aolab view: " << frames_rendered_ << " frames at "
              << live_.run().config().width << "x" << live_.run().config().height << " (" << window_.renderer()
              << "), medians: pipeline " << pipeline << " ms, display " << display << " ms, UI " << ui << " ms ("
              << 100.0 * ui / (pipeline + display + ui) << " % of the frame)\n";
    if (error_)
      std::cout << std::setprecision(4) << "aolab view: final AO against the reference: RMSE " << (*error_)[kRmse]
                << ", SSIM " << (*error_)[kSsim] << ", bias " << (*error_)[kBias] << "\n";
  }
  return 0;
}

void Viewer::frame() {
  const Clock::time_point start = Clock::now();
  const float seconds = frames_rendered_ == 0 ? 0.0f : static_cast<float>(milliseconds(start - last_frame_) * 1e-3);
  last_frame_ = start;
  apply_file_changes();

  const Clock::time_point ui_start = Clock::now();
  imgui_.begin_frame();
  double ui_ms = milliseconds(Clock::now() - ui_start);
  handle_input(seconds);
  follow_camera_path();
  render_pipeline();
  choices_ = display_choices(live_.run().renderer());
  update_reference();
  if (frames_rendered_ + 1 == options_.frames) wait_for_reference();
  measure_error();

  const Clock::time_point display_start = Clock::now();
  draw_image();
  glFinish();
  display_ms_.push_back(milliseconds(Clock::now() - display_start));

  const Clock::time_point draw_start = Clock::now();
  draw_ui();
  imgui_.end_frame();
  glFinish();
  ui_ms += milliseconds(Clock::now() - draw_start);
  ui_ms_.push_back(ui_ms);

  ++frames_rendered_;
  if (options_.screenshot && frames_rendered_ == options_.frames) write_window_png(*options_.screenshot);
  window_.swap_buffers();
}

void Viewer::apply_file_changes() {
  const LivePipeline::Update update = live_.poll(std::chrono::milliseconds(0));
  for (const std::filesystem::path& file : update.changed) report("changed " + file.string());
  for (const std::string& error : update.errors) std::cerr << error << "\n";
  if (!update.errors.empty())
    errors_ = update.errors;
  else if (update.rebuilt)
    errors_.clear();
  if (update.rebuilt) pipeline_changed();
}

void Viewer::pipeline_changed() {
  camera_.set_pose(live_.run().config().camera);
  results_changed();
}

void Viewer::results_changed() {
  error_.reset();
  reference_checked_ = false;
}

void Viewer::handle_input(float seconds) {
  const ImGuiIO& io = ImGui::GetIO();
  GLFWwindow* window = window_.window();
  const bool f1_down = glfwGetKey(window, GLFW_KEY_F1) == GLFW_PRESS;
  if (f1_down && !f1_was_down_) ui_visible_ = !ui_visible_;
  f1_was_down_ = f1_down;

  bool moved = false;
  const glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
  if (!io.WantCaptureMouse) {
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
  live_.run().set_camera(camera);
  camera_moved_ = Clock::now();
  results_changed();
}

void Viewer::render_pipeline() {
  Renderer& renderer = live_.run().renderer();
  renderer.render_frame();
  pipeline_ms_.push_back(renderer.timings().frame_ms.back());
  timings_.add(renderer.timings());
}

void Viewer::update_reference() {
  if (std::optional<RunReference> result = reference_job_.take_result()) {
    reference_ = std::move(*result);
    reference_image_.upload(reference_->visibility);
    error_.reset();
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

void Viewer::measure_error() {
  if (shown_ != kErrorChoice || error_ || !reference_is_current()) return;
  const std::vector<AoImage> images = ao_images(live_.run());
  if (images.empty()) return;
  const Image& reference = reference_->visibility;
  error_ = compare_ao(reference, images.back().visibility, geometry_mask(reference), &reference_->depth).all;
}

DisplayChoice Viewer::shown_choice() const {
  for (const DisplayChoice& choice : choices_)
    if (choice.label == shown_) return choice;
  return choices_.front();
}

void Viewer::draw_image() {
  DisplayChoice choice = shown_choice();
  const Camera& camera = live_.run().renderer().camera();
  if (choice.inspected) {
    choice.texture = live_.run().renderer().inspected(choice.label);
    if (!choice.texture) choice = choices_.front();  // copied from the next frame on
  } else if (choice.label == kReferenceChoice || choice.label == kErrorChoice) {
    if (!reference_)
      choice = choices_.front();  // until the first reference arrives
    else if (choice.label == kReferenceChoice)
      choice.texture = reference_image_.texture();
    else
      choice.texture = final_ao_texture();
  }
  // The reference is of the visible frame; every other image covers the guard band too.
  const glm::vec2 band =
      choice.label == kReferenceChoice ? glm::vec2(0.0f) : live_.run().renderer().enlarged_frame().band_fraction();
  display_.draw(choice, camera, window_width(), window_height(), band, reference_image_.texture());
}

Texture Viewer::final_ao_texture() const {
  Texture found;
  for (const DisplayChoice& choice : choices_)
    if (choice.mode == DisplayMode::Visibility && choice.label.ends_with(".ao")) found = choice.texture;
  return found;
}

void Viewer::rebuild(PipelineConfig config) {
  try {
    live_.set_config(std::move(config));
    errors_.clear();
    pipeline_changed();
  } catch (const std::exception& error) {
    report(error.what());
    errors_ = {error.what()};
  }
}

void Viewer::edit_params(const std::string& pass, ParamValues params, bool base) {
  try {
    live_.run().set_params(pass, std::move(params), base);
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
    write_final_png(folder / "final.png", live_.run());
    dump_outputs(folder, live_.run());
    write_camera_json(folder / "camera.json", live_.run());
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

int Viewer::window_height() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_.window(), &width, &height);
  return std::max(height, 1);
}

}  // namespace aolab
