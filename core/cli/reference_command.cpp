#include "cli/commands.hpp"
#include "cli/output_folder.hpp"
#include "cli/reference_options.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"
#include "pipeline/run_report.hpp"

#include <iostream>
#include <memory>

namespace aolab {

namespace {

struct ReferenceArgs {
  PipelineOptions pipeline;
  ReferenceOptions reference;
  Occluders occluders = Occluders::Scene;
  std::filesystem::path out = "out";
};

void declare_reference_options(CLI::App& command, ReferenceArgs& args) {
  add_config_argument(command, args.pipeline);
  add_path(command, "--out", "DIR", args.out, "where reference.pfm, reference.png, depth.pfm and camera.json go");
  add_pipeline_options(command, args.pipeline);
  command.add_flag_callback("--screen-space", [&args] { args.occluders = Occluders::ScreenSpace; },
                            "traces the rays against the depth buffer as a height field instead: the screen-space "
                            "limit, what a perfect screen-space method would output (rays leaving the screen are open)")
      ->group("reference");
  add_reference_options(command, args.reference);
}

int reference_command(const ReferenceArgs& parsed) {
  if (parsed.reference.layers != 1 && parsed.occluders != Occluders::ScreenSpace)
    throw UsageError("--layers sets the screen-space limit's layers: add --screen-space");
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

}  // namespace

Command declare_reference(CLI::App& aolab) {
  return declare_command<ReferenceArgs>(
      aolab, "reference",
      "Ray-traces the ground truth (Embree) for the pixels the pipeline's G-buffer produced. Each pixel casts "
      "cosine-weighted rays as long as the AO pass's radius. Writes DIR/reference.pfm (visibility, sky = -1) and .png, DIR/depth.pfm and "
      "DIR/camera.json. Results are cached in $AOLAB_CACHE_DIR (default ~/.cache/aolab), checked on every read: a bad "
      "entry is set aside and traced again (see cache).",
      declare_reference_options, reference_command);
}

}  // namespace aolab
