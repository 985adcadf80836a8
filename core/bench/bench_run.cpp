#include "bench/bench_run.hpp"

#include "bench/accuracy_cells.hpp"
#include "bench/folder_lock.hpp"
#include "bench/machine_info.hpp"
#include "bench/results_store.hpp"
#include "bench/row_cells.hpp"
#include "bench/sweep_check.hpp"
#include "bench/sweep_file.hpp"
#include "gl/context.hpp"
#include "io/config_values.hpp"
#include "pipeline/pipeline_run.hpp"
#include "reference/run_reference.hpp"
#include "scene/builtin_scenes.hpp"
#include "stability/stability_cases.hpp"

#include <algorithm>

namespace aolab {
namespace {

constexpr int kQuickDivisor = 8;
constexpr int kQuickMinSide = 8;
constexpr int kQuickRays = 16;
constexpr int kQuickStabilityFrames = 4;

// --quick: the same sweep at an eighth of each side, one frame and few rays, to try a sweep out.
// One warm-up frame stays: the first frame compiles the programs.
void make_quick(Sweep& sweep) {
  sweep.name += "-quick";
  sweep.frames = 1;
  sweep.warmup = std::min(sweep.warmup, 1);
  sweep.reference.rays = std::min(sweep.reference.rays, kQuickRays);
  sweep.stability.frames = std::min(sweep.stability.frames, kQuickStabilityFrames);
  for (SweepSeries& series : sweep.series)
    for (SweepSize& size : series.sizes) {
      size.width = std::max(size.width / kQuickDivisor, kQuickMinSide);
      size.height = std::max(size.height / kQuickDivisor, kQuickMinSide);
    }
}

// After the timed frames, which the measures' camera moves must not disturb.
void add_stability_cells(ResultRow& row, PipelineRun& run, const Sweep& sweep) {
  if (sweep.stability.measures.empty() || !ao_radius(run.config())) return;
  StabilitySettings settings;
  settings.frames = sweep.stability.frames;
  settings.rays = sweep.reference.rays;
  settings.cache_dir = reference_cache_dir();
  if (sweep.reference.radius) settings.reference_radius = static_cast<float>(*sweep.reference.radius);
  for (const std::string& measure : sweep.stability.measures) {
    const SequenceResult result = measure == "jitter" ? measure_jitter(run, settings) : measure_orbit(run, settings);
    for (const auto& [name, value] : flicker_numbers(result.flicker)) row.set("stability." + measure + "." + name, value);
  }
}

ResultRow measure(const BenchPlan& plan, const Combination& combination, const PluginRegistry& plugins,
                  const std::filesystem::path& folder, const std::string& renderer, const MachineInfo& machine,
                  const BenchProgress& progress) {
  PipelineRun run(plugins, plan.configs[static_cast<std::size_t>(combination.index)]);
  run.render(plan.sweep.frames, plan.sweep.warmup);
  ResultRow row;
  add_identity_cells(row, plan.identity, combination, run.config(), plan.sweep.frames, plan.sweep.warmup);
  add_timing_cells(row, run.renderer().timings());
  const std::optional<double> fixed = plan.sweep.reference.radius;
  std::optional<float> radius = ao_radius(run.config());  // the reference's, as in the row
  if (radius && fixed) radius = static_cast<float>(*fixed);
  const std::string what = image_set_name(combination) + (radius ? " r " + format_number(*radius) + " m" : "");
  add_accuracy_cells(row, run, combination, plan.sweep.reference, folder, [&](int done, int total) {
    if (progress.reference) progress.reference(what, done, total);
  });
  add_stability_cells(row, run, plan.sweep);
  add_machine_cells(row, machine, renderer);
  return row;
}

}  // namespace

BenchPlan plan_bench(const std::filesystem::path& sweep_file, const Shard& shard, bool quick,
                     const PluginRegistry& plugins) {
  BenchPlan plan{load_sweep(sweep_file), {}, {}, shard, {}};
  if (quick) make_quick(plan.sweep);
  plan.combinations = expand_sweep(plan.sweep);
  plan.configs = check_combinations(plan.combinations, plugins, builtin_scene_names());
  plan.identity = {plan.sweep.name, sweep_hash(plan.sweep, plan.combinations), sweep_file.string(),
                   static_cast<int>(plan.combinations.size()), shard.whole() ? "all" : shard.str()};
  return plan;
}

BenchOutcome run_bench(const BenchPlan& plan, const PluginRegistry& plugins, const std::filesystem::path& folder,
                       const ContextRequest& context_request, const BenchProgress& progress) {
  std::filesystem::create_directories(folder);
  const FolderLock lock(folder);
  claim_folder(folder, plan.identity);
  ResultsStore store(folder);
  BenchOutcome outcome;
  std::vector<const Combination*> todo;
  for (const Combination& combination : plan.combinations) {
    if (!plan.shard.contains(combination.index)) continue;
    ++outcome.in_shard;
    if (store.has(combination.key)) ++outcome.already_done;
    else todo.push_back(&combination);
  }
  if (todo.empty()) return outcome;
  // Passes render into their own targets; the context's default framebuffer is never read.
  const std::unique_ptr<GlContext> context = create_context(context_request, 64, 64);
  const MachineInfo machine = machine_info();
  if (progress.rows) progress.rows(0, static_cast<int>(todo.size()));
  for (const Combination* combination : todo) {
    store.append(measure(plan, *combination, plugins, folder, context->renderer(), machine, progress));
    ++outcome.rendered;
    if (progress.rows) progress.rows(outcome.rendered, static_cast<int>(todo.size()));
  }
  return outcome;
}

}  // namespace aolab
