// What a run leaves behind: timings.json, camera.json, the timing table, and dumped outputs.
#pragma once

#include "io/json.hpp"
#include "pipeline/pipeline_run.hpp"

#include <filesystem>
#include <ostream>
#include <string>

namespace aolab {

struct RunSummary {
  std::string renderer;  // GL_RENDERER / GL_VERSION
  int warmup_frames = 0;
};

// `accuracy`, unless null, is written as timings.json's "accuracy": the error of every AO image
// against the reference (accuracy_json).
void write_timings_json(const std::filesystem::path& file, PipelineRun& run, const RunSummary& summary,
                        const Json& accuracy = nullptr);
void write_camera_json(const std::filesystem::path& file, const PipelineRun& run);
void print_timing_table(std::ostream& out, PipelineRun& run, const RunSummary& summary);
// DIR/<pass>.<slot>.pfm (exact floats) and .png (for eyes) for every computed output.
void dump_outputs(const std::filesystem::path& folder, PipelineRun& run);
// DIR/final.png from the final pass's first output.
void write_final_png(const std::filesystem::path& file, PipelineRun& run);

}  // namespace aolab
