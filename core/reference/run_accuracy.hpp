// A run's accuracy: each AO image it computed against the reference and, given the screen-space
// limit, against that limit too (the estimator's own error), with the limit against the reference
// (what no screen-space method can know); and the study's percent of pixels different on the
// final colour image.
#pragma once

#include "io/json.hpp"
#include "metrics/error_metrics.hpp"
#include "metrics/image_difference.hpp"
#include "reference/run_reference.hpp"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace aolab {

struct AoAccuracy {
  std::string pass;
  std::string slot;
  AoComparison comparison;                     // against the full reference
  std::optional<AoComparison> against_limit;   // against the screen-space limit
};

struct LimitAccuracy {
  ReferenceSettings settings;
  bool from_cache = false;
  AoComparison comparison;  // the limit against the full reference
};

struct RunAccuracy {
  ReferenceSettings settings;
  bool reference_from_cache = false;
  std::vector<AoAccuracy> images;  // every computed AO image, in pass order
  std::optional<LimitAccuracy> limit;
  // When the final pass blends AO into a `color` input: the final image against that colour
  // without AO (the study's measure of how much AO changes the picture), and against the colour
  // darkened by the reference instead (how far the technique's picture is from the true one).
  std::optional<DifferentPixels> final_vs_no_ao;
  std::optional<DifferentPixels> final_vs_reference;
};

// `limit`, when given, is the screen-space limit traced for the same pixels as `reference`.
RunAccuracy measure_accuracy(const PipelineRun& run, const RunReference& reference,
                             const RunReference* limit = nullptr);
Json accuracy_json(const RunAccuracy& accuracy);
void print_accuracy_table(std::ostream& out, const RunAccuracy& accuracy);

}  // namespace aolab
