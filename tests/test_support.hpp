// Shared by the tests: one headless GL context, the plugins (real and test-only), temp files,
// pipelines from YAML text, and image statistics.
#pragma once

#include "image/image.hpp"
#include "pipeline/pipeline_run.hpp"
#include "plugin/plugin_registry.hpp"

#include <glm/glm.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace aolab::test {

void ensure_gl_context();
// A KHR_debug error fails the test that caused it, unless one of these is alive: then it is counted.
class ExpectedGlErrors {
 public:
  ExpectedGlErrors();
  ~ExpectedGlErrors();
  ExpectedGlErrors(const ExpectedGlErrors&) = delete;
  ExpectedGlErrors& operator=(const ExpectedGlErrors&) = delete;
  int seen() const;

 private:
  int seen_before_;
};  // creates the process's headless context once and makes it current
const PluginRegistry& plugins();  // the build's plugins plus tests/plugins, loaded once

std::filesystem::path temp_dir();  // fresh per call, removed at exit
std::filesystem::path write_file(const std::filesystem::path& file, const std::string& text);

// A pipeline from YAML text (written to a temp file), validated and built on the test context.
std::unique_ptr<PipelineRun> make_run(const std::string& yaml, const std::vector<std::string>& overrides = {});
// The message of the ConfigError that validating `yaml` throws; a test failure when it loads.
std::string load_error(const std::string& yaml, const std::vector<std::string>& overrides = {});

// Pixel coordinates of a world-space point in a run's output (x right, y up from the bottom).
glm::ivec2 project(const PipelineRun& run, glm::vec3 world);
// The world point that pixel centre shows at linear view depth `depth`.
glm::vec3 unproject(const PipelineRun& run, glm::ivec2 pixel, float depth);

struct Stats {
  float min, max;
  double mean, variance;
};
Stats channel_stats(const Image& image, int channel = 0);

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};
CommandResult run_cli(const std::string& arguments);  // the aolab command, stderr into the output
CommandResult run_command(const std::string& shell_command);

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace aolab::test
