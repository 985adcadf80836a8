// The search of `aolab tune` over the unit cube of a search space: the start point, a Latin
// hypercube of 3 points per dimension spread over the whole space, then a derivative-free local
// search of NLopt from the best points found: BOBYQA (a quadratic model of the error within the
// bounds), or COBYLA with the time budget as an inequality constraint when there is one, until the
// number of distinct evaluations is reached. Several starts share the evaluations left equally.
// Deterministic for a seed, given the same evaluations.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace aolab {

struct SearchPoint {
  std::vector<double> unit;
  std::string key;  // what the point sets, e.g. "radius=1.25 samples=9": equal keys are one evaluation
  double error = 0;
  double ms = 0;
};

struct SearchSettings {
  int evaluations = 100;              // distinct points, the start point included
  std::optional<double> budget_ms;    // the AO passes' time limit
  std::uint64_t seed = 1;
  // Local searches that share the evaluations left after the start, from its best points; one takes
  // them all (and when it converges early the next best point takes the rest).
  int starts = 1;
};

struct SearchFunctions {
  std::function<std::string(std::span<const double> unit)> key;
  std::function<SearchPoint(std::span<const double> unit, const std::string& key)> evaluate;
  std::function<void(int done, int total, const SearchPoint& best)> progress;  // may be empty
};

bool within_budget(const SearchPoint& point, const SearchSettings& settings);

// The distinct points evaluated, in order, the start first. Throws a ConfigError located at
// --budget-ms when no point of the space-filling start fits the budget, naming the cheapest.
std::vector<SearchPoint> run_search(std::span<const double> start, const SearchSettings& settings,
                                    const SearchFunctions& functions);

// `count` points of the unit cube in `dimensions`, one in each of `count` slices of every axis.
std::vector<std::vector<double>> latin_hypercube(std::size_t dimensions, int count, std::uint64_t seed);

}  // namespace aolab
