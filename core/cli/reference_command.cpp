#include "cli/commands.hpp"
#include "cli/output_folder.hpp"
#include "cli/reference_options.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"
#include "pipeline/run_report.hpp"

#include <iostream>

namespace aolab {

namespace {

struct ReferenceArgs {
  PipelineOptions pipeline;
  ReferenceOptions reference;
  Occluders occluders = Occluders::Scene;
  std::filesystem::path out = "out";
};

ReferenceArgs parse_reference_args(std::span<const std::string> args) {
  ReferenceArgs parsed;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--out") parsed.out = reader.value_of(arg);
    else if (arg == "--screen-space") parsed.occluders = Occluders::ScreenSpace;
    else if (!parsed.pipeline.parse("reference", arg, reader) && !parsed.reference.parse(arg, reader))
      throw UsageError("unknown option '" + arg + "' for 'reference'");
  }
  if (parsed.reference.layers != 1 && parsed.occluders != Occluders::ScreenSpace)
    throw UsageError("--layers sets the screen-space limit's layers: add --screen-space");
  return parsed;
}

}  // namespace

int reference_command(std::span<const std::string> args) {
  const ReferenceArgs parsed = parse_reference_args(args);
  const PluginRegistry plugins = load_plugins_or_warn();
  PipelineConfig config = parsed.pipeline.load("reference", plugins);
  parsed.reference.settings(config, parsed.occluders);  // fails now, before any rendering, when there is no radius
  require_output_folder(parsed.out);

  std::unique_ptr<GlContext> context = create_context(parsed.pipeline.context, 64, 64);
  PipelineRun run(plugins, std::move(config));
  run.render(1);
  const RunReference reference = trace_with_progress(run, parsed.reference, parsed.occluders);

  write_reference_files(parsed.out, reference);
  write_camera_json(parsed.out / "camera.json", run);
  std::cout << "wrote " << (parsed.out / "reference.pfm").string() << " (sky = " << kNoGeometry << "), "
            << (parsed.out / "reference.png").string() << ", depth.pfm and camera.json\n";
  return 0;
}

}  // namespace aolab
