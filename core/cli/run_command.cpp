#include "cli/commands.hpp"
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

RunArgs parse_run_args(std::span<const std::string> args) {
  RunArgs parsed;
  bool reference_option_given = false;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--out") parsed.out = reader.value_of(arg);
    else if (arg == "--frames") parsed.frames = parse_count(arg, reader.value_of(arg), 1, kMaxFrames);
    else if (arg == "--warmup") parsed.warmup = parse_count(arg, reader.value_of(arg), 0, kMaxFrames);
    else if (arg == "--dump") parsed.dump = true;
    else if (arg == "--watch") parsed.watch = true;
    else if (arg == "--strict") parsed.strict = true;
    else if (arg == "--reference") parsed.with_reference = true;
    else if (arg == "--limit") parsed.with_limit = true;
    else if (parsed.reference.parse(arg, reader)) reference_option_given = true;
    else if (!parsed.pipeline.parse("run", arg, reader)) throw UsageError("unknown option '" + arg + "' for 'run'");
  }
  if ((reference_option_given || parsed.with_limit) && !parsed.with_reference)
    throw UsageError(
        "--rays, --radius, --falloff, --thickness, --march-step, --layers, --limit and --no-cache set up the reference: "
        "add --reference");
  if (parsed.reference.layers != 1 && !parsed.with_limit)
    throw UsageError("--layers sets the screen-space limit's layers: add --limit");
  if (parsed.watch && parsed.with_reference)
    throw UsageError("--reference cannot be combined with --watch (tracing takes far longer than an edit)");
  return parsed;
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

}  // namespace

int run_command(std::span<const std::string> args) {
  const RunArgs parsed = parse_run_args(args);
  return parsed.watch ? run_watching(parsed) : run_once(parsed);
}

}  // namespace aolab
