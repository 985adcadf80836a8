#include "bench/bench_merge.hpp"
#include "bench/bench_run.hpp"
#include "bench/report_script.hpp"
#include "cli/commands.hpp"
#include "cli/command_line.hpp"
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
  std::optional<std::filesystem::path> sweep;
  std::optional<std::filesystem::path> out;
  Shard shard;
  ContextRequest context;
  bool quick = false;
  bool no_report = false;
};

struct MergeArgs {
  std::vector<std::filesystem::path> shards;
  std::filesystem::path out;
  bool no_report = false;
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

void declare_bench_options(CLI::App& command, BenchArgs& args) {
  add_path(command, "sweep", "SWEEP.yaml", args.sweep, "the sweep file, e.g. configs/bench/quick.yaml");
  add_path(command, "--out", "DIR", args.out, "where the rows, charts and report go (default out/bench/<sweep name>)");
  add_parsed<Shard>(command, "--shard", "I/N", args.shard, parse_shard, "runs every Nth combination from the Ith");
  command.add_flag("--quick", args.quick, "runs it at 1/8 size, 1 frame, 16 rays");
  command.add_flag("--no-report", args.no_report, "skips the charts and report.html");
  add_backend_options(command, args.context);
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

void declare_merge_options(CLI::App& command, MergeArgs& args) {
  add_paths(command, "shards", "DIR", args.shards, "the shard folders of one sweep")->required();
  add_path(command, "--out", "DIR", args.out, "the merged folder")->required();
  command.add_flag("--no-report", args.no_report, "skips the charts and report.html");
}

int merge_command(const MergeArgs& args) {
  const std::filesystem::path& out = args.out;
  const std::vector<std::filesystem::path>& shards = args.shards;
  require_output_folder(out);
  const MergeOutcome merged = merge_results(shards, out);
  std::cout << "merged " << merged.rows << " of " << merged.combinations << " rows into "
            << (out / "results.csv").string() << "\n";
  if (merged.rows < merged.combinations)
    std::cerr << "aolab: warning: " << merged.combinations - merged.rows
              << " combinations are missing: a shard was not given or has not finished\n";
  return args.no_report ? 0 : report_or_warn(out);
}


int bench_command(const BenchArgs& parsed, const CLI::App& command) {
  if (!parsed.sweep) throw_missing(command, *command.get_option("sweep"));
  const PluginRegistry plugins = load_plugins_or_warn();
  const BenchPlan plan = plan_bench(*parsed.sweep, parsed.shard, parsed.quick, plugins);
  const std::filesystem::path folder = parsed.out.value_or(default_folder(plan));
  require_output_folder(folder);

  std::unique_ptr<ProgressBar> rows_bar, reference_bar;
  const BenchOutcome outcome = run_bench(plan, plugins, folder, parsed.context, progress_bars(rows_bar, reference_bar));
  if (rows_bar) rows_bar->finish();
  std::cout << "sweep '" << plan.sweep.name << "' shard " << plan.identity.shard << ": " << outcome.in_shard
            << " combinations, " << outcome.already_done << " already done, " << outcome.rendered << " rendered into "
            << (folder / "results.csv").string() << "\n";
  return parsed.no_report ? 0 : report_or_warn(folder);
}

int report_command(const std::filesystem::path& folder) {
  if (!std::filesystem::exists(folder / "results.csv"))
    throw UsageError("'" + folder.string() + "' has no results.csv: give a folder that aolab bench wrote");
  return report_or_warn(folder);
}

}  // namespace

std::vector<Command> declare_bench(CLI::App& aolab) {
  const Command bench = declare_command<BenchArgs>(
      aolab, "bench",
      "Renders, times and measures every combination of a sweep file. The combinations are techniques x scenes and "
      "views x sizes x parameter grid; every pass is timed (median, p10, p90) and the AO compared with the ray-traced "
      "reference. Appends each row to DIR/results.csv and DIR/results.jsonl as it finishes, so a rerun skips "
      "finished rows; then writes the charts and DIR/report.html (see report). Each row's clock column says whether "
      "<pass>.primary_ms is GPU time (gpu) or wall time (wall).",
      declare_bench_options, bench_command);
  bench.app->require_subcommand(0, 1);
  return {bench, declare_command<MergeArgs>(*bench.app, "merge",
                                            "Joins shard folders of one sweep into one, checking they come from the "
                                            "same sweep and do not overlap.",
                                            declare_merge_options, merge_command)};
}

Command declare_report(CLI::App& aolab) {
  return declare_command<std::filesystem::path>(
      aolab, "report", "Writes DIR/charts/*.png and DIR/report.html from DIR/results.csv (python3-matplotlib).",
      [](CLI::App& command, std::filesystem::path& folder) {
        add_path(command, "folder", "DIR", folder, "a folder that aolab bench wrote")->required();
      },
      report_command);
}

}  // namespace aolab
