// A pipeline that follows its sources: the config file, every shader file its programs read, the
// plugin libraries it uses, the scene file it names. What `aolab run --watch` and the viewer's hot reload drive. Needs a
// current GL context.
#pragma once

#include "pipeline/pipeline_config.hpp"
#include "pipeline/pipeline_run.hpp"
#include "plugin/plugin_registry.hpp"
#include "shader/file_watcher.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace aolab {

class LivePipeline {
 public:
  // `load_config` re-reads and validates the config against the given registry (it throws
  // ConfigError etc.); the first call happens in the constructor and must succeed.
  using ConfigLoader = std::function<PipelineConfig(const PluginRegistry&)>;
  LivePipeline(PluginRegistry plugins, ConfigLoader load_config);

  PipelineRun& run() { return *run_; }
  const PluginRegistry& plugins() const { return plugins_; }

  // Replaces the pipeline with an edited one (the viewer's changes: technique, base, scene,
  // parameters, size); rebuilds the renderer, keeping the program cache and, if the scene is the same,
  // the loaded scene. Throws like PipelineRun's constructor.
  void set_config(PipelineConfig config);

  struct Update {
    std::vector<std::filesystem::path> changed;  // the files that changed
    std::vector<std::string> errors;             // one message each; the last good state is kept
    std::vector<std::string> dropped_edits;      // edits a re-read config overrode (see carry_edits)
    bool rebuilt = false;                        // something changed what renders: render again
  };
  // Applies what changed on disk: shader files (rebuilds those programs), the config file
  // (re-reads it, keeping the edits made since on what the file did not change; on error keeps the
  // last good pipeline), plugin libraries (reloads them; on error keeps the old), the scene file
  // (loads it again, keeping the camera). Waits up to `timeout` for a change (0 = never blocks; the viewer calls it each
  // frame). Errors that point at a file line are followed by that line, indented.
  Update poll(std::chrono::milliseconds timeout);

 private:
  void reload_plugins(const std::vector<std::filesystem::path>& libraries, Update& update);
  void reload_config(Update& update);
  void reload_shaders(Update& update);
  void reload_scene(Update& update);
  void watch_sources();

  PluginRegistry plugins_;  // the renderer refers to it: replaced in place
  ConfigLoader load_config_;
  PipelineConfig loaded_;  // as the config file was last read: what set_config's edits are told from
  std::unique_ptr<PipelineRun> run_;
  // The shader files of a re-read config whose new program did not build: the program is not in
  // the cache, so fixing them re-reads the config.
  std::vector<std::filesystem::path> config_shaders_;
  FileWatcher watcher_;
};

}  // namespace aolab
