// A PipelineConfig written back as a pipeline YAML file that load_pipeline reads to the same
// config: every parameter of every pass (defaults too), the camera, the output size and the scene.
// What the viewer's "save config" writes.
#pragma once

#include "pipeline/pipeline_config.hpp"

#include <filesystem>
#include <string>

namespace aolab {

// Numbers are written as the shortest text that reads back to the same value, so `aolab run`
// renders a saved config to the same bytes. A scene file is written as an absolute path.
std::string pipeline_yaml(const PipelineConfig& config);
void write_pipeline_yaml(const std::filesystem::path& file, const PipelineConfig& config);

}  // namespace aolab
