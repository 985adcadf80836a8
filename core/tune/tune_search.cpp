#include "tune/tune_search.hpp"

#include "io/config_error.hpp"
#include "io/config_values.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <numeric>
#include <random>

namespace aolab {
namespace {

constexpr double kInitialStep = 0.1;     // of the unit cube: the local search's first steps
constexpr double kUnitTolerance = 1e-3;  // finer than any parameter's rounding matters
constexpr int kRepeatsPerEvaluation = 20;  // points the optimiser may revisit (free) per new one

// A uniform double in [0, 1) from the top 53 bits: the same on every platform, unlike std's distributions.
double unit_draw(std::mt19937_64& random) { return static_cast<double>(random() >> 11) * 0x1.0p-53; }

// Points of the space-filling start per dimension. Their number does not depend on the number of
// evaluations, so a rerun asking for more evaluations replays the same start from the folder.
constexpr int kSpaceFillingPerDimension = 3;

class Search {
 public:
  Search(const SearchSettings& settings, const SearchFunctions& functions) : settings_(settings), functions_(functions) {}

  bool full() const { return static_cast<int>(points_.size()) >= settings_.evaluations; }
  int size() const { return static_cast<int>(points_.size()); }
  // The local search under way stops at `count` points in all.
  void limit_to(int count) { limit_ = count; }
  std::vector<SearchPoint> take() { return std::move(points_); }

  // The point's evaluation, from an earlier visit when its key was seen; nothing when it is new and
  // the evaluations, or the local search's share of them, are spent.
  const SearchPoint* evaluate(std::span<const double> unit) {
    const std::string key = functions_.key(unit);
    if (const auto found = by_key_.find(key); found != by_key_.end()) return &points_[found->second];
    if (spent()) return nullptr;
    SearchPoint point = functions_.evaluate(unit, key);
    point.unit.assign(unit.begin(), unit.end());
    point.key = key;
    by_key_.emplace(key, points_.size());
    points_.push_back(std::move(point));
    if (functions_.progress) functions_.progress(static_cast<int>(points_.size()), settings_.evaluations, *best());
    return &points_.back();
  }

  // The most accurate point within the budget, else the cheapest one.
  const SearchPoint* best() const {
    const SearchPoint* chosen = nullptr;
    for (const SearchPoint& point : points_) {
      const bool fits = within_budget(point, settings_);
      if (!chosen) chosen = &point;
      else if (fits != within_budget(*chosen, settings_)) chosen = fits ? &point : chosen;
      else if (fits ? point.error < chosen->error : point.ms < chosen->ms) chosen = &point;
    }
    return chosen;
  }

  // The points within the budget, most accurate first: where the local searches start.
  std::vector<std::vector<double>> starts() const {
    std::vector<const SearchPoint*> feasible;
    for (const SearchPoint& point : points_)
      if (within_budget(point, settings_)) feasible.push_back(&point);
    std::stable_sort(feasible.begin(), feasible.end(),
                     [](const SearchPoint* a, const SearchPoint* b) { return a->error < b->error; });
    std::vector<std::vector<double>> units;
    for (const SearchPoint* point : feasible) units.push_back(point->unit);
    return units;
  }

  void local_search(std::vector<double> start);

 private:
  bool spent() const { return full() || size() >= limit_; }
  struct Call {
    Search* search;
    nlopt_opt optimizer;
    std::exception_ptr failure;
  };
  // NLopt's callbacks: C functions, so nothing may be thrown through them.
  static double error_at(unsigned n, const double* x, double*, void* data);
  static double over_budget_at(unsigned n, const double* x, double*, void* data);
  static const SearchPoint* visit(unsigned n, const double* x, Call& call);

  const SearchSettings& settings_;
  const SearchFunctions& functions_;
  std::vector<SearchPoint> points_;
  std::map<std::string, std::size_t> by_key_;
  int limit_ = std::numeric_limits<int>::max();
};

const SearchPoint* Search::visit(unsigned n, const double* x, Call& call) {
  try {
    const SearchPoint* point = call.search->evaluate({x, n});
    if (!point || call.search->spent()) nlopt_force_stop(call.optimizer);
    return point;
  } catch (...) {
    call.failure = std::current_exception();
    nlopt_force_stop(call.optimizer);
    return nullptr;
  }
}

double Search::error_at(unsigned n, const double* x, double*, void* data) {
  const SearchPoint* point = visit(n, x, *static_cast<Call*>(data));
  return point ? point->error : HUGE_VAL;
}

double Search::over_budget_at(unsigned n, const double* x, double*, void* data) {
  Call& call = *static_cast<Call*>(data);
  const SearchPoint* point = visit(n, x, call);
  return point ? point->ms - *call.search->settings_.budget_ms : 0;
}

void Search::local_search(std::vector<double> start) {
  const unsigned n = static_cast<unsigned>(start.size());
  // BOBYQA's quadratic model walks a valley that COBYLA's ever-shrinking steps creep along, but it
  // takes bounds only: a budget needs COBYLA's inequality constraint.
  nlopt_opt optimizer = nlopt_create(settings_.budget_ms ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, n);
  Call call{this, optimizer, nullptr};
  nlopt_set_lower_bounds1(optimizer, 0);
  nlopt_set_upper_bounds1(optimizer, 1);
  nlopt_set_min_objective(optimizer, error_at, &call);
  if (settings_.budget_ms) nlopt_add_inequality_constraint(optimizer, over_budget_at, &call, 0);
  nlopt_set_initial_step1(optimizer, kInitialStep);
  nlopt_set_xtol_abs1(optimizer, kUnitTolerance);
  nlopt_set_maxeval(optimizer, kRepeatsPerEvaluation * settings_.evaluations);
  double value = 0;
  nlopt_optimize(optimizer, start.data(), &value);
  nlopt_destroy(optimizer);
  if (call.failure) std::rethrow_exception(call.failure);
}

}  // namespace

bool within_budget(const SearchPoint& point, const SearchSettings& settings) {
  return !settings.budget_ms || point.ms <= *settings.budget_ms;
}

std::vector<std::vector<double>> latin_hypercube(std::size_t dimensions, int count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<std::vector<double>> points(static_cast<std::size_t>(count), std::vector<double>(dimensions));
  std::vector<int> slices(static_cast<std::size_t>(count));
  for (std::size_t axis = 0; axis < dimensions; ++axis) {
    std::iota(slices.begin(), slices.end(), 0);
    for (std::size_t i = slices.size(); i > 1; --i)  // Fisher-Yates, with the portable draw
      std::swap(slices[i - 1], slices[static_cast<std::size_t>(unit_draw(random) * static_cast<double>(i))]);
    for (std::size_t i = 0; i < points.size(); ++i)
      points[i][axis] = (slices[i] + unit_draw(random)) / static_cast<double>(count);
  }
  return points;
}

std::vector<SearchPoint> run_search(std::span<const double> start, const SearchSettings& settings,
                                    const SearchFunctions& functions) {
  nlopt_srand(static_cast<unsigned long>(settings.seed));
  Search search(settings, functions);
  search.evaluate(start);
  const int spread = kSpaceFillingPerDimension * static_cast<int>(start.size());
  for (const std::vector<double>& point : latin_hypercube(start.size(), spread, settings.seed))
    if (!search.full()) search.evaluate(point);
  if (settings.budget_ms && search.starts().empty())
    throw ConfigError({{}, 0, 0, "--budget-ms " + format_number(*settings.budget_ms)},
                      "no evaluated point fits the budget: the cheapest, " + search.best()->key + ", takes " +
                          format_number(std::round(search.best()->ms * 100) / 100) + " ms");
  const std::vector<std::vector<double>> starts = search.starts();
  for (std::size_t i = 0; i < starts.size() && !search.full(); ++i) {
    const int sharing = settings.starts - static_cast<int>(i);  // the starts still to come, this one included
    search.limit_to(sharing > 1 ? search.size() + (settings.evaluations - search.size()) / sharing
                                : std::numeric_limits<int>::max());
    search.local_search(starts[i]);
  }
  return search.take();
}

}  // namespace aolab
