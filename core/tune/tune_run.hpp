// `aolab tune`: a search of a pipeline's declared parameters for the lowest error against the
// ray-traced reference over some views, within a time budget, recorded in a folder so that an
// interrupted tune continues where it stopped.
#pragma once

#include "gl/context.hpp"
#include "tune/search_space.hpp"
#include "tune/tune_objective.hpp"
#include "tune/tune_search.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace aolab {

// How the views' errors make one objective.
enum class ViewAggregate { Mean, Worst };

struct TunePlan {
  PipelineConfig config;            // the input config as given, without views or size
  std::vector<ViewSpec> views;      // tuned on
  std::vector<ViewSpec> validation; // only measured, before and after
  SearchSpace space;
  ReferenceSettings reference;
  std::size_t metric = kRmse;  // an index into metrics()
  ViewAggregate aggregate = ViewAggregate::Mean;
  // The search minimises the objective plus this weight times the mean squared distance, in the
  // unit cube, from the declared defaults: a many-parameter technique kept near its published values.
  double prior_weight = 0;
  SearchSettings search;
  std::string identity_hash;  // of everything that decides the evaluations (see tune_identity_hash)
  ContextRequest context;     // the GL backend that renders the evaluations
};

// FNV-1a over the config file's text, the option texts that change it (--set, --size, views),
// the reference, the metric and how it is aggregated, the prior, the space's parameter names, the
// budget, the seed and the starts: not the number of evaluations, so a rerun with more continues
// the same search.
std::string tune_identity_hash(const TunePlan& plan, const std::vector<std::string>& option_texts);

struct TuneProgress {
  std::function<void(const std::string& what, int done, int total)> reference;
  std::function<void(int done, int total, const SearchPoint& best)> evaluations;
};

struct TunedSide {  // the start or the tuned point, measured again with more frames
  SearchPoint point;
  Measurement views;
  Measurement validation;  // empty views without --validate
};

struct TuneOutcome {
  std::vector<SearchPoint> points;  // every distinct evaluation, the start first
  int already_done = 0;             // found in DIR/evaluations.jsonl
  TunedSide before;
  TunedSide after;
  bool after_fits_remeasured = true;  // false: no candidate stayed within the budget when timed again
  std::vector<std::string> view_names;
  std::vector<std::string> validation_names;
  std::string final_ao_pass;
  double seconds = 0;
};

// Runs on a fresh headless context; throws ConfigError for a folder of another tune (DIR/sweep.json)
// or a budget that no space-filling point meets.
TuneOutcome run_tune(const TunePlan& plan, const PluginRegistry& plugins, const std::filesystem::path& folder,
                     const TuneProgress& progress);

}  // namespace aolab
