// The cells of a result row that say how close the run came to ray-traced AO: the reference and the
// screen-space limit at the AO pass's radius (cached, so once per scene, view, size and radius),
// compared with every AO image the pipeline computed: the technique's raw output and the blurred one.
#pragma once

#include "bench/combination.hpp"
#include "bench/result_row.hpp"
#include "bench/sweep.hpp"
#include "metrics/error_metrics.hpp"
#include "pipeline/pipeline_run.hpp"
#include "reference/reference_ao.hpp"

#include <filesystem>

namespace aolab {

// PREFIX.pixels and PREFIX.<metric id> for every declared metric, then the same per region as
// PREFIX.<region>.<metric id>.
void add_comparison(ResultRow& row, const std::string& prefix, const AoComparison& comparison);

// ref.rays, ref.falloff, radius, final_ao (the last AO image's pass), and per AO image of pass P
// the comparison cells (add_comparison) with the prefix err.P; the same against the screen-space limit (infinite thickness) as
// err_vs_limit.P.*, and the limit against the reference as limit.* (what no screen-space method
// can know). A combination that saves images writes them under folder/images/ and
// names them in `images` and `ref.image`. Where the final pass blends AO into a colour, the study's
// percent of pixels different: diff.final_vs_no_ao.* and diff.final_vs_reference.*
// {ignore_nothing_percent, ignore_less_percent}. A pipeline with no radius gets no error cells.
void add_accuracy_cells(ResultRow& row, const PipelineRun& run, const Combination& combination,
                        const ReferenceSpec& spec, const std::filesystem::path& folder,
                        const ReferenceProgress& progress);

}  // namespace aolab
