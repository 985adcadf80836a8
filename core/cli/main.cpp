#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"
#include "io/config_error.hpp"
#include "io/text_escape.hpp"
#include "scene/scene_error.hpp"

#include <iostream>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr const char* kUsage = R"(usage: aolab <command> [options]

commands:
  run CONFIG [--out DIR] [--size WxH] [--scene SCENE] [--view NAME] [--set KEY=VALUE]... [--frames N]
             [--warmup N] [--dump] [--watch] [--strict] [--backend auto|osmesa|egl|glfw] [--device N]
             [--reference [--rays N] [--radius R] [--falloff F] [--no-cache] [--limit [--thickness T] [--layers 1|2]]]
      Renders the pipeline headless and writes DIR/final.png and DIR/timings.json; --dump
      also writes every pass output as DIR/<pass>.<slot>.pfm and .png, and DIR/camera.json.
      SCENE is a built-in name or a scene, glTF or OBJ file; --view puts the camera at one of the
      scene's views (--set camera.* still changes it). --reference compares every AO image with
      the (cached) ray-traced reference, as `reference` makes it, and adds the errors to the table
      and to timings.json; --limit adds the screen-space limit (`reference --screen-space`; minutes
      at 1280x720) and every image's error against it. --frames N renders N measured
      frames after the warm-up ones; the outputs are the last frame's. --watch keeps running:
      whenever the config, a shader it reads or a plugin library changes, it re-renders and rewrites the outputs (an error keeps the last good
      pipeline) until Ctrl-C; it cannot be combined with --reference. --set output.guard_band=F
      (0 to 0.5) renders F of the width and height beyond each side, so the passes see what is just
      off screen; every image, metric and reference is of the visible frame, the timings of all.
      Warnings for plugin authors (run, view and bench): a parameter no shader declares as u_<id>
      and the plugin never reads, a u_* uniform nothing sets; run also reports NaN/Inf pixels in
      any pass output every frame and under the --reference errors. --strict makes them errors
      (exit code 1). --backend picks the GL
      backend: auto (the default: EGL on a hardware device when there is one, else OSMesa), osmesa
      (llvmpipe), egl (the first hardware device of EGL_EXT_platform_device, else Mesa's surfaceless
      platform; --device N takes device N of the EGL device list) or glfw (a window); the table's
      renderer line names it. On a hardware renderer each pass's GL_TIME_ELAPSED is the first
      figure (gl ms) and wall time the second; on a software one wall time comes first.
  view CONFIG [--compare CONFIG_B [--compare-view VIEW] [--no-share]] [--size WxH] [--scene SCENE]
              [--view NAME] [--set KEY=VALUE]... [--out DIR] [--show IMAGE] [--frames N --screenshot FILE]
      Renders the pipeline live in a window (GLFW), with panels for every pass's timings, the
      parameters, the image shown (final, any pass output, the ray-traced reference, the signed
      error), the camera and saving; shaders, the config, plugins and the scene file reload when
      their files change, keeping the edits made in the window. The render follows the window's
      size (--size is the first). --compare shows CONFIG_B (read with the same options) beside it
      on the same camera, split by a draggable divider; VIEW is split, A, B or difference (A - B
      in the error's colours); B takes A's outputs for the passes that compute the same (its
      G-buffer, when both read the same one), unless --no-share. F1 hides the panels. --show starts
      on IMAGE (final, PASS.SLOT, reference or error). --frames N renders N frames and exits; --screenshot writes the
      window's PNG after the last one. "save config" and "screenshot" write to DIR (default out).
  reference CONFIG [--out DIR] [--size WxH] [--scene SCENE] [--view NAME] [--set KEY=VALUE]...
                   [--rays N] [--radius R] [--falloff none|linear|quadratic|smooth] [--no-cache]
                   [--screen-space [--thickness T|infinite] [--march-step PX] [--layers 1|2]]
                   [--backend B] [--device N]
      Ray-traces the ground truth (Embree) for the pixels the pipeline's G-buffer produced: N
      cosine-weighted rays (default 256) of length R (default: the AO pass's radius) per pixel.
      --screen-space traces the same rays against the depth buffer as a height field instead: the
      screen-space limit, what a perfect screen-space method would output (a ray is blocked where
      it passes less than T metres behind the depth surface, default infinite; rays leaving the
      screen are open); it is marched every PX pixels (default 0.5). --layers 2 adds the
      G-buffer's second layer (the nearest surface min_separation behind the first): a ray is
      blocked less than T behind either layer, open between them (needs a finite T).
      Writes DIR/reference.pfm (visibility, sky = -1) and .png, DIR/depth.pfm and DIR/camera.json.
      Falloffs other than none give obscurance instead of occlusion. Results are cached in
      $AOLAB_CACHE_DIR (default ~/.cache/aolab), checked on every read: a bad entry is set aside
      and traced again (see cache); --no-cache traces anew. --backend and --device
      pick the GL backend that renders the G-buffer, as for run.
  bench SWEEP.yaml [--out DIR] [--quick] [--shard I/N] [--no-report] [--backend B] [--device N]
      Renders every combination of the sweep (techniques x scenes and views x sizes x parameter
      grid), times every pass (median, p10, p90) and compares the AO with the ray-traced
      reference; appends each row to DIR/results.csv and DIR/results.jsonl (default DIR:
      out/bench/<sweep name>) as it finishes, so a rerun skips finished rows. --shard I/N runs
      every Nth combination from the Ith; --quick runs it at 1/8 size, 1 frame, 16 rays. Then
      writes the charts and DIR/report.html (see report).
  stability CONFIG... [--out DIR] [--size WxH] [--scene SCENE --view NAME] [--set KEY=VALUE]...
                      [--frames N] [--rays N] [--radii R,R,...] [--no-report]
      Measures each technique's stability against the ray-traced reference (traced for every
      frame, cached): jitter (N frames, default 16, at Halton(2,3) sub-pixel offsets) and orbit (N
      frames turned 0.25 degrees each about the view's target) at SCENE/NAME (default forge/front),
      and the failure cases at their own scenes: halo, screen_edge, thin, thin_occluder,
      grazing_floor, radius (forge/front at each R, default 0.1,0.3,1,3,10,30,100 m), banding and
      sky. Default size 320x180, 256 reference rays. Writes DIR/stability.json,
      DIR/stability.csv, DIR/images/ (the worst frame of each measure beside its reference) and
      DIR/charts/stability-*.png (default DIR: out/stability); see docs/stability.md.
      writes the charts and DIR/report.html (see report). --backend and --device as for run;
      each row's clock column says whether <pass>.primary_ms is GPU time (gpu) or wall time (wall).
  bench merge DIR... --out DIR [--no-report]
      Joins shard folders of one sweep into one, checking they come from the same sweep and do
      not overlap.
  report DIR
      Writes DIR/charts/*.png and DIR/report.html from DIR/results.csv (python3-matplotlib).
  tune CONFIG --reference-radius R [--scene S] [--view V]... [--size WxH] [--set KEY=VALUE]...
             [--budget-ms B] [--metric M] [--params ID,...] [--evaluations N]
             [--seed N] [--validate SCENE:VIEW,...|none] [--objective mean|worst] [--prior W]
             [--starts K] [--rays N] [--falloff F] [--out DIR] [--no-chart] [--all-techniques]
      Searches the AO pass's declared parameters (and its base's; others as PASS.ID in --params,
      e.g. blur.radius) for the lowest error of the final AO against the ray-traced reference of
      radius R, averaged over the views (each --view of the latest --scene; without any, the
      tuning set default, forge/front, creature/three_quarter, village/street, validated on
      forge/anvil, creature/back, village/aerial, bunny/profile) or the worst of them, plus W
      times the mean squared distance from the declared defaults in the unit cube, with the AO
      passes within B ms: a Latin hypercube, then NLopt's BOBYQA (COBYLA with a budget) from the
      best K points (default 1), sharing the evaluations left, N distinct evaluations (default
      100) in all. M: the error to minimise, any declared metric that ranks (rmse, the default;
      mae, bias as |bias|, p99_abs, ssim as 1 - ssim, fitted_rmse, nonfinite).
      Each evaluation is appended to DIR/evaluations.jsonl (default DIR: out/tune/<config name>),
      so a rerun continues. Writes DIR/tuned.yaml (the config with the tuned values), DIR/tune.json
      (before and after, every metric and view), DIR/search.png (the search's chart, unless
      --no-chart) and prints the table; --validate adds views that are measured before and after
      but not tuned on. --all-techniques tunes every technique that can run as the AO pass into
      DIR/<technique> and prints the most accurate of them all at budgets from the cheapest up.
  recommend --budget-ms B [--radius R] [--metric rmse|mae|fitted_rmse] DIR...
      Prints the most accurate technique and parameters whose AO pass and blur fit B ms, from the
      results.jsonl of bench folders and the evaluations.jsonl of tune folders (at the largest
      size among them; errors and times are means over the views of a setting).
  cache [--verify | --prune [--max-size SIZE] [--older-than DAYS] | --clear]
      Lists the reference cache ($AOLAB_CACHE_DIR/reference, default ~/.cache/aolab/reference): its
      entries, their total size and the least and most recent use. --verify checks every entry
      (header, size, checksum, every value a visibility or the sky marker) and names the bad ones,
      exit code 1 if any. --prune removes bad entries set aside by a run and stale files, then
      entries unused for more than DAYS days, then the least recently used until the rest fit
      SIZE (bytes, or with K, M, G or T: 500M, 2G). --clear removes every entry. Other aolab
      processes may use the cache meanwhile: they find an entry whole or not at all.
  scenes [--json] | scenes --export SCENE FILE.glb | scenes --generate TRIANGLES FILE.glb
      Lists the built-in scenes with their triangle counts, bounds, views and camera paths;
      --export writes any scene (a built-in name or a scene, glTF or OBJ file) as binary glTF;
      --generate writes a field of 64 tori on a floor of about TRIANGLES triangles (2306 to
      16000000), the same file for the same count: for measuring how costs grow with triangles.
  plugins [--json | --markdown ID | --paths]
      Lists every plugin found with its declared parameters, inputs and outputs; --markdown
      prints one plugin's parameter table for the docs; --paths prints where this aolab reads
      from: its libaolab_core, the plugin folders and shader roots in search order, and each
      plugin's library. AOLAB_PLUGIN_PATH and AOLAB_SHADER_PATH take ':'-separated folders,
      searched first.
  new-plugin NAME [--dir DIR] [--kind fullscreen|multipass]
      Writes a technique to build outside the aolab tree into DIR (default ./NAME): CMakeLists.txt
      (find_package(aolab), aolab_add_plugin), NAME.cpp, its shader (multipass: an estimate and a
      depth-aware blur), NAME.yaml and a README with the build-check-render loop. Built unchanged
      against an install, it passes `aolab check` and renders.
  check PLUGIN...
      The conformance suite for techniques found on the plugin search path, at 96x64 with the
      radius at 1 m: a flat plane stays unoccluded (min >= 0.98) from above and obliquely, a
      contact crease darkens (< 0.8) while open floor stays bright (> 0.95), darkening grows with
      the declared intensity parameter, values are finite and in [0, 1] with 1 on sky, every
      parameter reaches a shader or the plugin's code and every u_* uniform is set, and a base
      technique does the same under mssao. One line per check with its measured value; exit
      code 1 when one fails.
  compare A.pfm B.pfm [--mask M.pfm] [--depth D.pfm] [--json]
      Compares the estimate B with the reference A over A's geometry pixels (A marks sky -1; with
      --mask, only where M is nonzero as well): RMSE, MAE, bias, p99 absolute error, SSIM and a
      linear fit, over all pixels and the border, open floor and silhouette regions (the silhouette
      needs depth: --depth D, or depth.pfm beside A). Colour (3-channel) images give the percent of
      pixels different instead, ignoring nothing and ignoring less (Resemble.js-style).
)";

// The usage entries of kUsage for `command` (its lines from "  <command> " to the next entry), or
// empty when it has none.
std::string command_usage(const std::string& command) {
  const std::string_view usage = kUsage;
  std::string entries;
  for (std::size_t at = usage.find("\n  " + command + " "); at != std::string_view::npos;
       at = usage.find("\n  " + command + " ", at + 1)) {
    std::size_t end = at + 1;
    do end = usage.find('\n', end) + 1;
    while (end < usage.size() && usage.compare(end, 6, "      ") == 0);
    entries += "usage: aolab " + std::string(usage.substr(at + 3, end - at - 3));
  }
  return entries;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  const std::span<const std::string> rest(args.begin() + 1, args.end());
  if (rest.size() == 1 && (rest[0] == "--help" || rest[0] == "-h") && !command_usage(command).empty()) {
    std::cout << command_usage(command);
    return 0;
  }
  try {
    if (command == "run") return aolab::run_command(rest);
    if (command == "view") return aolab::view_command(rest);
    if (command == "plugins") return aolab::plugins_command(rest);
    if (command == "scenes") return aolab::scenes_command(rest);
    if (command == "reference") return aolab::reference_command(rest);
    if (command == "compare") return aolab::compare_command(rest);
    if (command == "bench") return aolab::bench_command(rest);
    if (command == "report") return aolab::report_command(rest);
    if (command == "tune") return aolab::tune_command(rest);
    if (command == "recommend") return aolab::recommend_command(rest);
    if (command == "new-plugin") return aolab::new_plugin_command(rest);
    if (command == "check") return aolab::check_command(rest);
    if (command == "stability") return aolab::stability_command(rest);
    if (command == "cache") return aolab::cache_command(rest);
    throw aolab::UsageError("unknown command '" + command + "' (commands: run, view, reference, compare, bench, report, stability, tune, recommend, cache, plugins, scenes, new-plugin, check)");
  } catch (const aolab::ConfigError& error) {
    std::cerr << aolab::one_line(error.what()) << "\n";
    return 2;
  } catch (const aolab::SceneError& error) {
    std::cerr << aolab::one_line(error.what()) << "\n";
    return 2;
  } catch (const aolab::UsageError& error) {
    std::cerr << "aolab: " << aolab::one_line(error.what()) << "\n";
    return 2;
  } catch (const aolab::ContextError& error) {
    std::cerr << "aolab: " << aolab::one_line(error.what()) << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "aolab: error: " << error.what() << "\n";  // shader logs keep their lines
    return 1;
  }
}
