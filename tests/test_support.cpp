#include "test_support.hpp"

#include "check/conformance.hpp"
#include "gl/context.hpp"
#include <glad/gl.h>
#include "pipeline/pipeline_config.hpp"
#include "plugin/plugin_loader.hpp"
#include "scene/builtin_scenes.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace aolab::test {

namespace fs = std::filesystem;

namespace {

int expected_gl_error_scopes = 0;
int expected_gl_errors_seen = 0;

void GLAD_API_PTR fail_on_gl_error(GLenum /*source*/, GLenum type, GLuint /*id*/, GLenum /*severity*/,
                                   GLsizei /*length*/, const GLchar* message, const void* /*user*/) {
  if (type != GL_DEBUG_TYPE_ERROR) return;
  if (expected_gl_error_scopes > 0) ++expected_gl_errors_seen;
  else ADD_FAILURE() << "GL error: " << message;
}

// KHR_debug errors fail the test that made the call: synchronous output runs the callback inside it.
void fail_tests_on_gl_errors() {
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  // Tests of bad shaders expect compile errors; those reach them through ShaderError.
  glDebugMessageControl(GL_DEBUG_SOURCE_SHADER_COMPILER, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
  glDebugMessageCallback(fail_on_gl_error, nullptr);
}

}  // namespace

ExpectedGlErrors::ExpectedGlErrors() : seen_before_(expected_gl_errors_seen) { ++expected_gl_error_scopes; }
ExpectedGlErrors::~ExpectedGlErrors() { --expected_gl_error_scopes; }
int ExpectedGlErrors::seen() const { return expected_gl_errors_seen - seen_before_; }

void ensure_gl_context() {
  static std::unique_ptr<GlContext> context = [] {
    std::unique_ptr<GlContext> created = create_osmesa_context();
    fail_tests_on_gl_errors();
    return created;
  }();
  context->make_current();
}

const PluginRegistry& plugins() {
  static const PluginRegistry registry = [] {
    setenv("AOLAB_SHADER_PATH", AOLAB_SOURCE_DIR "/tests/plugins", 1);
    PluginRegistry loaded;
    LoadReport report;
    load_plugins({AOLAB_BUILD_PLUGIN_DIR, AOLAB_TEST_PLUGIN_DIR}, loaded, report);
    return loaded;
  }();
  return registry;
}

fs::path temp_dir() {
  static const fs::path root = [] {
    fs::path folder = fs::temp_directory_path() / ("aolab_tests_" + std::to_string(getpid()));
    fs::create_directories(folder);
    std::atexit([] { fs::remove_all(fs::temp_directory_path() / ("aolab_tests_" + std::to_string(getpid()))); });
    return folder;
  }();
  static int counter = 0;
  fs::path folder = root / std::to_string(counter++);
  fs::create_directories(folder);
  return folder;
}

fs::path write_file(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

std::unique_ptr<PipelineRun> make_run(const std::string& yaml, const std::vector<std::string>& overrides) {
  const fs::path file = write_file(temp_dir() / "pipeline.yaml", yaml);
  PipelineConfig config = load_pipeline(file, overrides, plugins(), builtin_scene_names());
  ensure_gl_context();
  return std::make_unique<PipelineRun>(plugins(), std::move(config));
}

std::string load_error(const std::string& yaml, const std::vector<std::string>& overrides) {
  try {
    load_pipeline(write_file(temp_dir() / "pipeline.yaml", yaml), overrides, plugins(), builtin_scene_names());
  } catch (const ConfigError& error) {
    return error.message();
  }
  ADD_FAILURE() << "the pipeline loaded";
  return "";
}

glm::ivec2 project(const PipelineRun& run, glm::vec3 world) { return pixel_of(run, world); }

glm::vec3 unproject(const PipelineRun& run, glm::ivec2 pixel, float depth) {
  const Camera& camera = run.renderer().camera();
  const glm::mat4 eye_from_view = glm::inverse(camera.view);
  const glm::vec2 size(run.config().width, run.config().height);
  const glm::vec2 ndc = (glm::vec2(pixel) + 0.5f) / size * 2.0f - 1.0f;
  const glm::vec4 far = glm::inverse(camera.projection * camera.view) * glm::vec4(ndc, 1, 1);
  const glm::vec3 eye = glm::vec3(eye_from_view[3]);
  const glm::vec3 direction = glm::vec3(far) / far.w - eye;
  const glm::vec3 forward = -glm::vec3(eye_from_view[2]);
  return eye + direction * (depth / glm::dot(direction, forward));
}

Stats channel_stats(const Image& image, int channel) {
  Stats stats{std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest(), 0, 0};
  const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float value = image.at(x, y, channel);
      stats.min = std::min(stats.min, value);
      stats.max = std::max(stats.max, value);
      stats.mean += value;
    }
  stats.mean /= static_cast<double>(count);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double delta = image.at(x, y, channel) - stats.mean;
      stats.variance += delta * delta;
    }
  stats.variance /= static_cast<double>(count);
  return stats;
}

CommandResult run_cli(const std::string& arguments) {
  return run_command(std::string(AOLAB_CLI) + " " + arguments + " 2>&1");
}

CommandResult run_command(const std::string& shell_command) {
  FILE* pipe = popen(shell_command.c_str(), "r");
  CommandResult result{-1, {}};
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace aolab::test
