#include "bench/bench_merge.hpp"
#include "bench/bench_run.hpp"
#include "bench/report_script.hpp"
#include "cli/commands.hpp"
#include "cli/output_folder.hpp"
#include "cli/pipeline_options.hpp"
#include "cli/progress_bar.hpp"
#include "cli/usage_error.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <vector>

namespace aolab {

namespace {

struct BenchArgs {
  std::filesystem::path sweep;
  std::optional<std::filesystem::path> out;
  Shard shard;
  ContextRequest context;
  bool quick = false;
  bool report = true;
};

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash != std::string::npos) {
    const int count = parse_count("--shard", text.substr(slash + 1), 1);
    const int index = parse_count("--shard", text.substr(0, slash), 1);
    if (index <= count) return {index, count};
  }
  throw UsageError("--shard expects I/N with 1 <= I <= N (e.g. 2/8), got '" + text + "'");
}

BenchArgs parse_bench_args(std::span<const std::string> args) {
  BenchArgs parsed;
  std::optional<std::filesystem::path> sweep;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--out") parsed.out = reader.value_of(arg);
    else if (arg == "--shard") parsed.shard = parse_shard(reader.value_of(arg));
    else if (arg == "--quick") parsed.quick = true;
    else if (arg == "--no-report") parsed.report = false;
    else if (parse_backend_option(arg, reader, parsed.context)) continue;
    else if (arg.starts_with("-")) throw UsageError("unknown option '" + arg + "' for 'bench'");
    else if (sweep) throw UsageError("'bench' takes one sweep file, got a second: '" + arg + "'");
    else sweep = arg;
  }
  if (!sweep) throw UsageError("'bench' needs a sweep file, e.g. aolab bench configs/bench/quick.yaml");
  parsed.sweep = *sweep;
  return parsed;
}

// out/bench/<sweep name>, with the shard, so that shards run side by side on one machine keep apart.
std::filesystem::path default_folder(const BenchPlan& plan) {
  std::string name = plan.sweep.name;
  if (!plan.shard.whole()) name += "-shard" + std::to_string(plan.shard.index) + "of" + std::to_string(plan.shard.count);
  return std::filesystem::path("out") / "bench" / name;
}

// The sweep's bar, and a bar per reference being traced; one line on a terminal at a time.
BenchProgress progress_bars(std::unique_ptr<ProgressBar>& rows, std::unique_ptr<ProgressBar>& reference) {
  BenchProgress progress;
  progress.rows = [&rows](int done, int total) {
    if (!rows) rows = std::make_unique<ProgressBar>("bench " + std::to_string(total) + " rows");
    rows->update(done, total);
  };
  progress.reference = [&reference, &rows](const std::string& what, int done, int total) {
    if (!reference) {
      if (done >= total) return;  // the end of a trace already shown
      if (rows) rows->finish();
      reference = std::make_unique<ProgressBar>("reference " + what);
    }
    reference->update(done, total);
    if (done < total) return;
    reference->finish();
    reference.reset();
  };
  return progress;
}

int report_or_warn(const std::filesystem::path& folder) {
  return announce_script_outcome(run_report_script(folder), {"the report", (folder / "report.html").string(), "rows",
                                                             folder / "results.csv", "aolab report " + folder.string()});
}

int merge_command(std::span<const std::string> args) {
  std::vector<std::filesystem::path> shards;
  std::optional<std::filesystem::path> out;
  bool report = true;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--out") out = reader.value_of(arg);
    else if (arg == "--no-report") report = false;
    else if (arg.starts_with("-")) throw UsageError("unknown option '" + arg + "' for 'bench merge'");
    else shards.emplace_back(arg);
  }
  if (shards.empty() || !out)
    throw UsageError("'bench merge' needs shard folders and --out, e.g. aolab bench merge a b --out merged");
  require_output_folder(*out);
  const MergeOutcome merged = merge_results(shards, *out);
  std::cout << "merged " << merged.rows << " of " << merged.combinations << " rows into "
            << (*out / "results.csv").string() << "\n";
  if (merged.rows < merged.combinations)
    std::cerr << "aolab: warning: " << merged.combinations - merged.rows
              << " combinations are missing: a shard was not given or has not finished\n";
  return report ? report_or_warn(*out) : 0;
}

}  // namespace

int bench_command(std::span<const std::string> args) {
  if (!args.empty() && args[0] == "merge") return merge_command(args.subspan(1));
  const BenchArgs parsed = parse_bench_args(args);
  const PluginRegistry plugins = load_plugins_or_warn();
  const BenchPlan plan = plan_bench(parsed.sweep, parsed.shard, parsed.quick, plugins);
  const std::filesystem::path folder = parsed.out.value_or(default_folder(plan));
  require_output_folder(folder);

  std::unique_ptr<ProgressBar> rows_bar, reference_bar;
  const BenchOutcome outcome = run_bench(plan, plugins, folder, parsed.context, progress_bars(rows_bar, reference_bar));
  if (rows_bar) rows_bar->finish();
  std::cout << "sweep '" << plan.sweep.name << "' shard " << plan.identity.shard << ": " << outcome.in_shard
            << " combinations, " << outcome.already_done << " already done, " << outcome.rendered << " rendered into "
            << (folder / "results.csv").string() << "\n";
  return parsed.report ? report_or_warn(folder) : 0;
}

int report_command(std::span<const std::string> args) {
  if (args.size() != 1 || args[0].starts_with("-"))
    throw UsageError("'report' takes one results folder, e.g. aolab report bench/quick");
  if (!std::filesystem::exists(std::filesystem::path(args[0]) / "results.csv"))
    throw UsageError("'" + args[0] + "' has no results.csv: give a folder that aolab bench wrote");
  return report_or_warn(args[0]);
}

}  // namespace aolab
