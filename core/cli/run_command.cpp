#include "cli/commands.hpp"
#include "cli/pipeline_options.hpp"
#include "cli/reference_options.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"
#include "pipeline/run_report.hpp"
#include "reference/run_accuracy.hpp"

#include <filesystem>
#include <iostream>
#include <optional>

namespace aolab {

namespace {

struct RunArgs {
  PipelineOptions pipeline;
  ReferenceOptions reference;
  bool with_reference = false;
  std::filesystem::path out = "out";
  int frames = 10;
  int warmup = 3;
  bool dump = false;
};

RunArgs parse_run_args(std::span<const std::string> args) {
  RunArgs parsed;
  bool reference_option_given = false;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--out") parsed.out = reader.value_of(arg);
    else if (arg == "--frames") parsed.frames = parse_count(arg, reader.value_of(arg), 1);
    else if (arg == "--warmup") parsed.warmup = parse_count(arg, reader.value_of(arg), 0);
    else if (arg == "--dump") parsed.dump = true;
    else if (arg == "--reference") parsed.with_reference = true;
    else if (parsed.reference.parse(arg, reader)) reference_option_given = true;
    else if (!parsed.pipeline.parse("run", arg, reader)) throw UsageError("unknown option '" + arg + "' for 'run'");
  }
  if (reference_option_given && !parsed.with_reference)
    throw UsageError("--rays, --radius, --falloff and --no-cache set up the reference: add --reference");
  return parsed;
}

}  // namespace

int run_command(std::span<const std::string> args) {
  const RunArgs parsed = parse_run_args(args);

  const PluginRegistry plugins = load_plugins_or_warn();
  PipelineConfig config = parsed.pipeline.load("run", plugins);
  if (parsed.with_reference) parsed.reference.settings(config);  // no radius: fail before rendering
  // Passes render into their own targets; the context's default framebuffer is never read.
  std::unique_ptr<GlContext> context = create_context(ContextKind::Headless, 64, 64);
  PipelineRun run(plugins, std::move(config));
  const RunSummary summary{context->renderer(), parsed.warmup};

  std::cerr << "aolab: rendering " << parsed.warmup << " warm-up + " << parsed.frames << " frames at "
            << run.config().width << "x" << run.config().height << "\n";
  run.render(parsed.frames, parsed.warmup);

  std::filesystem::create_directories(parsed.out);
  std::optional<RunAccuracy> accuracy;
  if (parsed.with_reference) {
    const RunReference reference = trace_with_progress(run, parsed.reference);
    accuracy = measure_accuracy(run, reference);
    if (parsed.dump) write_reference_files(parsed.out, reference);
  }
  write_final_png(parsed.out / "final.png", run);
  write_timings_json(parsed.out / "timings.json", run, summary, accuracy ? &*accuracy : nullptr);
  if (parsed.dump) {
    dump_outputs(parsed.out, run);
    write_camera_json(parsed.out / "camera.json", run);
  }
  print_timing_table(std::cout, run, summary);
  if (accuracy) print_accuracy_table(std::cout, *accuracy);
  std::cout << "wrote " << (parsed.out / "final.png").string() << ", " << (parsed.out / "timings.json").string()
            << (parsed.dump ? " and every pass output" : "") << "\n";
  return 0;
}

}  // namespace aolab
