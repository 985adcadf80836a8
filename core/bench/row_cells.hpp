// The cells of a result row that say what was measured and how long it took; accuracy_cells.hpp
// adds how close it came to the reference.
#pragma once

#include "bench/combination.hpp"
#include "bench/machine_info.hpp"
#include "bench/result_row.hpp"
#include "bench/sweep_identity.hpp"
#include "pipeline/pass_timings.hpp"
#include "pipeline/pipeline_config.hpp"

#include <string>

namespace aolab {

// sweep, sweep_hash, index, key, series, technique, config, scene, view, width, height, params,
// param.<key> per override, frames, warmup, ao_pass, samples.
void add_identity_cells(ResultRow& row, const SweepIdentity& sweep, const Combination& combination,
                        const PipelineConfig& config, int frames, int warmup);

// clock ("gpu" or "wall": which one <pass>.primary_ms is),
// <pass>.primary_ms.{median,p10,p90}, <pass>.wall_ms.{...},
// <pass>.gl_ms.{...}, <pass>.<section>.wall_ms.median, frame.wall_ms.{...} and host_overhead_ms.
void add_timing_cells(ResultRow& row, const FrameTimings& timings);

// renderer, host, cpu, cores, git, time (UTC, ISO 8601).
void add_machine_cells(ResultRow& row, const MachineInfo& machine, const std::string& renderer);

}  // namespace aolab
