#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/output_folder.hpp"
#include "cli/pipeline_options.hpp"
#include "cli/reference_options.hpp"
#include "cli/usage_error.hpp"
#include "cli/watch_loop.hpp"
#include "gl/context.hpp"
#include "pipeline/live_pipeline.hpp"
#include "pipeline/non_finite.hpp"
#include "pipeline/run_report.hpp"
#include "reference/run_accuracy.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

namespace aolab {

namespace {

struct RunArgs {
  PipelineOptions pipeline;
  ReferenceOptions reference;
  bool with_reference = false;
  bool with_limit = false;  // the screen-space limit too: minutes at 720p, so asked for
  std::filesystem::path out = "out";
  int frames = 10;
  int warmup = 3;
  bool dump = false;
  bool watch = false;
  bool strict = false;  // the plugin-author warnings fail the run
};

void declare_run_options(CLI::App& command, RunArgs& args) {
  add_config_argument(command, args.pipeline);
  add_path(command, "--out", "DIR", args.out, "where final.png, timings.json and the --dump files go");
  add_pipeline_options(command, args.pipeline);
  add_count(command, "--frames", args.frames, 1, kMaxFrames, "measured frames after the warm-up; the outputs are the last one's");
  add_count(command, "--warmup", args.warmup, 0, kMaxFrames, "frames rendered before the measured ones");
  command.add_flag("--dump", args.dump, "also writes every pass output as DIR/<pass>.<slot>.pfm and .png, and DIR/camera.json");
  command.add_flag("--watch", args.watch,
                   "keeps running: whenever the config, a shader it reads or a plugin library changes, re-renders and "
                   "rewrites the outputs (an error keeps the last good pipeline) until Ctrl-C");
  command.add_flag("--strict", args.strict,
                   "makes the plugin-author warnings errors (exit code 1): a parameter no shader declares and the plugin "
                   "never reads, a u_* uniform nothing sets, NaN/Inf pixels in a pass output");
  command.add_flag("--reference", args.with_reference,
                   "compares every AO image with the (cached) ray-traced reference, as `aolab reference` makes it, and "
                   "adds the errors to the table and to timings.json");
  command.add_flag("--limit", args.with_limit,
                   "with --reference: also the screen-space limit (`reference --screen-space`; minutes at 1280x720) and "
                   "every image's error against it")
      ->group("reference");
  add_reference_options(command, args.reference);
}

void check_run_args(const RunArgs& args, const CLI::App& command) {
  if (any_given(command, "reference") && !args.with_reference)
    throw UsageError(
        "--rays, --radius, --falloff, --thickness, --march-step, --layers, --limit and --no-cache set up the reference: "
        "add --reference");
  if (args.reference.layers != 1 && !args.with_limit)
    throw UsageError("--layers sets the screen-space limit's layers: add --limit");
  if (args.watch && args.with_reference)
    throw UsageError("--reference cannot be combined with --watch (tracing takes far longer than an edit)");
}

// Renders, reporting every measured frame's NaN/Inf outputs; returns how many warnings there were
// (the uniform audit's too).
int render(PipelineRun& run, const RunArgs& args) {
  std::cerr << "aolab: rendering " << args.warmup << " warm-up + " << args.frames << " frames at "
            << run.config().width << "x" << run.config().height << "\n";
  int warnings = 0;
  run.render(args.frames, args.warmup, [&](int frame) {
    for (const NonFiniteOutput& found : non_finite_outputs(run)) {
      std::cerr << "aolab: warning: frame " << frame << ": " << found.output << " has " << found.pixels
                << " NaN/Inf pixels\n";
      ++warnings;
    }
  });
  return warnings + static_cast<int>(run.renderer().warnings().size());
}

void fail_if_strict(const RunArgs& args, int warnings) {
  if (args.strict && warnings > 0)
    throw std::runtime_error(std::to_string(warnings) + " warning(s) above, and --strict makes them errors");
}

// final.png, timings.json and, with --dump, every pass output; then the table.
void write_outputs(PipelineRun& run, const RunArgs& args, const RunSummary& summary, const RunAccuracy* accuracy) {
  write_final_png(args.out / "final.png", run);
  write_timings_json(args.out / "timings.json", run, summary, accuracy ? accuracy_json(*accuracy) : Json());
  if (args.dump) {
    dump_outputs(args.out, run);
    write_camera_json(args.out / "camera.json", run);
  }
  print_timing_table(std::cout, run, summary);
  if (accuracy) print_accuracy_table(std::cout, *accuracy);
  std::cout << "wrote " << (args.out / "final.png").string() << ", " << (args.out / "timings.json").string()
            << (args.dump ? " and every pass output" : "") << std::endl;
}

int run_once(const RunArgs& args) {
  const PluginRegistry plugins = load_plugins_or_warn();
  PipelineConfig config = args.pipeline.load("run", plugins);
  if (args.with_reference) args.reference.settings(config);  // no radius: fail before rendering
  require_output_folder(args.out);
  // Passes render into their own targets; the context's default framebuffer is never read.
  std::unique_ptr<GlContext> context = create_context(args.pipeline.context, 64, 64);
  PipelineRun run(plugins, std::move(config));
  const RunSummary summary{context->renderer(), args.warmup};
  fail_if_strict(args, render(run, args));

  std::optional<RunAccuracy> accuracy;
  if (args.with_reference) {
    const RunReference reference = trace_with_progress(run, args.reference);
    std::optional<RunReference> limit;
    if (args.with_limit) limit = trace_with_progress(run, args.reference, Occluders::ScreenSpace);
    accuracy = measure_accuracy(run, reference, limit ? &*limit : nullptr);
    for (const NonFiniteOutput& found : non_finite_outputs(run))
      std::cerr << "aolab: warning: the errors below are over " << found.output << ", which has " << found.pixels
                << " NaN/Inf pixels\n";
    if (args.dump) write_reference_files(args.out, reference);
  }
  write_outputs(run, args, summary, accuracy ? &*accuracy : nullptr);
  return 0;
}

int run_watching(const RunArgs& args) {
  require_output_folder(args.out);
  std::unique_ptr<GlContext> context = create_context(args.pipeline.context, 64, 64);
  LivePipeline live(load_plugins_or_warn(),
                    [&](const PluginRegistry& plugins) { return args.pipeline.load("run", plugins); });
  const RunSummary summary{context->renderer(), args.warmup};
  const auto render_and_write = [&] {
    render(live.run(), args);  // --strict ends a one-off run; a watched one keeps going
    write_outputs(live.run(), args, summary, nullptr);
  };
  render_and_write();
  watch_until_interrupted(live, render_and_write);
  return 0;
}

int run_command(const RunArgs& args, const CLI::App& command) {
  check_run_args(args, command);
  return args.watch ? run_watching(args) : run_once(args);
}

}  // namespace

Command declare_run(CLI::App& aolab) {
  return declare_command<RunArgs>(
      aolab, "run",
      "Renders the pipeline headless and writes DIR/final.png and DIR/timings.json, with every pass timed. On a "
      "hardware renderer each pass's GL_TIME_ELAPSED is the first figure (gl ms) and wall time the second; on a "
      "software one wall time comes first. --set output.guard_band=F (0 to 0.5) renders F of the width and height "
      "beyond each side, so the passes see what is just off screen; every image, metric and reference is of the "
      "visible frame.",
      declare_run_options, run_command);
}

}  // namespace aolab
