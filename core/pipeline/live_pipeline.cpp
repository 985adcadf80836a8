#include "pipeline/live_pipeline.hpp"

#include "pipeline/config_edits.hpp"
#include "pipeline/config_rebind.hpp"
#include "plugin/plugin_loader.hpp"
#include "scene/scene_loader.hpp"
#include "shader/shader_source.hpp"
#include "shader/source_excerpt.hpp"

#include <algorithm>
#include <iterator>
#include <utility>

namespace aolab {

namespace fs = std::filesystem;

LivePipeline::LivePipeline(PluginRegistry plugins, ConfigLoader load_config)
    : plugins_(std::move(plugins)),
      load_config_(std::move(load_config)),
      loaded_(load_config_(plugins_)),
      run_(std::make_unique<PipelineRun>(plugins_, loaded_)) {
  watch_sources();
}

void LivePipeline::set_config(PipelineConfig config) {
  run_->reconfigure(plugins_, std::move(config));
  watch_sources();
}

LivePipeline::Update LivePipeline::poll(std::chrono::milliseconds timeout) {
  Update update;
  update.changed = watcher_.changed(timeout);
  if (update.changed.empty()) return update;
  std::vector<fs::path> libraries;
  std::copy_if(update.changed.begin(), update.changed.end(), std::back_inserter(libraries),
               [this](const fs::path& file) { return plugins_.entry_from(file) != nullptr; });
  if (!libraries.empty()) reload_plugins(libraries, update);
  const auto changed = [&](const fs::path& file) {
    return std::find(update.changed.begin(), update.changed.end(), file) != update.changed.end();
  };
  if (changed(run_->config().file) || std::any_of(config_shaders_.begin(), config_shaders_.end(), changed))
    reload_config(update);
  if (changed(run_->config().scene)) reload_scene(update);
  reload_shaders(update);
  watch_sources();
  return update;
}

// The renderer refers to plugins_, so the reloaded registry takes its place, and the old one is put
// back if the pipeline does not rebuild on the new plugins.
void LivePipeline::reload_plugins(const std::vector<fs::path>& libraries, Update& update) {
  PluginRegistry reloaded = plugins_;
  LoadReport report;
  bool any_reloaded = false;
  for (const fs::path& file : libraries) any_reloaded = reload_plugin(file, reloaded, report) || any_reloaded;
  update.errors.insert(update.errors.end(), report.problems.begin(), report.problems.end());
  if (!any_reloaded) return;
  PluginRegistry previous = std::exchange(plugins_, std::move(reloaded));
  try {
    run_->reconfigure(plugins_, rebind_plugins(run_->config(), plugins_));
    loaded_ = rebind_plugins(loaded_, plugins_);
    update.rebuilt = true;
  } catch (const std::exception& error) {
    plugins_ = std::move(previous);
    update.errors.push_back(with_source_lines(error.what()));
  }
}

void LivePipeline::reload_config(Update& update) {
  config_shaders_.clear();
  try {
    PipelineConfig reread = load_config_(plugins_);
    CarriedEdits carried = carry_edits(loaded_, run_->config(), reread);
    run_->reconfigure(plugins_, std::move(carried.config));
    loaded_ = std::move(reread);
    update.dropped_edits = std::move(carried.dropped);
    update.rebuilt = true;
  } catch (const ShaderError& error) {
    for (const ShaderFile& file : error.files()) config_shaders_.push_back(file.path);
    update.errors.push_back(with_source_lines(error.what()));
  } catch (const std::exception& error) {
    update.errors.push_back(with_source_lines(error.what()));
  }
}

void LivePipeline::reload_shaders(Update& update) {
  const ProgramCache::ReloadResult reloaded = run_->programs().reload_changed();
  if (!reloaded.rebuilt.empty()) update.rebuilt = true;
  for (const std::string& error : reloaded.errors) update.errors.push_back(with_source_lines(error));
}

void LivePipeline::reload_scene(Update& update) {
  try {
    run_->reload_scene(plugins_);
    update.rebuilt = true;
  } catch (const std::exception& error) {
    update.errors.push_back(with_source_lines(error.what()));
  }
}

// Every plugin library is watched, not only those the config names: a pass may run others as
// children (MSSAO runs blur).
void LivePipeline::watch_sources() {
  std::vector<fs::path> files = run_->programs().all_files();
  files.insert(files.end(), config_shaders_.begin(), config_shaders_.end());
  files.push_back(run_->config().file);
  if (scene_file_kind(run_->config().scene)) files.emplace_back(run_->config().scene);
  for (const PluginRegistry::Entry& entry : plugins_.entries())
    if (!entry.file.empty()) files.push_back(entry.file);
  watcher_.set_files(files);
}

}  // namespace aolab
