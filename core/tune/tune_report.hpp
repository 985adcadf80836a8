// What `aolab tune` leaves in its folder and prints: DIR/tuned.yaml (the input config with the
// tuned values and a comment saying what they were tuned for), DIR/tune.json (before and after,
// every metric, every view) and a table of the same.
#pragma once

#include "tune/tune_run.hpp"

#include <filesystem>
#include <ostream>

namespace aolab {

// The input config with the tuned values set.
PipelineConfig tuned_config(const TunePlan& plan, const TuneOutcome& outcome);

void write_tuned_yaml(const std::filesystem::path& file, const TunePlan& plan, const TuneOutcome& outcome);
void write_tune_json(const std::filesystem::path& file, const TunePlan& plan, const TuneOutcome& outcome);
// One line per view (tuned views, then validation views): the chosen metric, RMSE and bias, before
// and after, and the AO time.
void print_tune_table(std::ostream& out, const TunePlan& plan, const TuneOutcome& outcome);

}  // namespace aolab
