// The viewer's logic that needs no window: saving a config, swapping techniques, editing
// parameters the way the sliders do, edits carried over a reload, the camera controller,
// cancelling a reference, the debounced render size, the comparison's tables and the window
// parts left around the panel.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "pipeline/config_edits.hpp"
#include "pipeline/config_rebind.hpp"
#include "pipeline/config_writer.hpp"
#include "pipeline/technique_switch.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"
#include "viewer/comparison_table.hpp"
#include "viewer/orbit_camera.hpp"
#include "viewer/pixel_rect.hpp"
#include "viewer/reference_job.hpp"
#include "viewer/render_size.hpp"

namespace aolab::test {
namespace {

const std::string kAlchemyPipeline = R"(output: {width: 64, height: 48}
scene: corner
camera: {eye: [2.2, 1.6, 2.6], target: [0, 0.3, 0], fov_y_deg: 55}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - {name: ao, plugin: alchemy, params: {radius: 0.7, samples: 8}, inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}
  - {name: blur, plugin: blur, inputs: {ao: ao.ao, depth: gbuffer.depth}}
)";

std::vector<std::string> ids(const std::vector<const PluginDescriptor*>& plugins) {
  std::vector<std::string> result;
  for (const PluginDescriptor* plugin : plugins) result.emplace_back(plugin->id);
  return result;
}

PipelineConfig reload(const std::string& yaml) {
  return load_pipeline(write_file(temp_dir() / "saved.yaml", yaml), {}, plugins(), builtin_scene_names());
}

TEST(SavedConfig, RendersToTheSameBytes) {
  auto run = make_run(kAlchemyPipeline);
  ParamValues params = run->config().passes[1].params;
  params.values[params.index_of("radius")] = {0.3141592653589793};
  run->set_params("ao", params);
  CameraConfig camera = run->config().camera;
  OrbitCamera controller(camera);
  controller.orbit({37.0f, -11.0f});
  controller.dolly(1.3f);
  run->set_camera(controller.pose());
  run->render(1);

  const std::string saved = pipeline_yaml(run->config());
  PipelineRun again(plugins(), reload(saved));
  again.render(1);
  EXPECT_EQ(again.read("blur", "ao").pixels, run->read("blur", "ao").pixels) << saved;
  EXPECT_EQ(again.config().camera.eye, run->config().camera.eye);
  EXPECT_NE(saved.find("radius: 0.3141592653589793"), std::string::npos) << saved;
}

TEST(SavedConfig, KeepsAWrappersBaseAndEveryListElement) {
  auto run = make_run(R"(output: {width: 32, height: 32}
scene: corner
passes:
  - {name: gbuffer, plugin: gbuffer}
  - {name: ao, plugin: mssao, params: {levels: 3, weights: [1, 0.25, 0.125]}, base: {plugin: sao, params: {radius: 0.5}}, inputs: {depth: gbuffer.depth}}
)");
  const PipelineConfig saved = reload(pipeline_yaml(run->config()));
  ASSERT_TRUE(saved.passes[1].base);
  EXPECT_EQ(saved.passes[1].base->plugin, "sao");
  EXPECT_EQ(saved.passes[1].base->params.values, run->config().passes[1].base->params.values);
  EXPECT_EQ(saved.passes[1].params.list("weights"), (std::vector<double>{1, 0.25, 0.125}));
}

TEST(ParameterEdit, ChangesTheAoThroughTheSlidersPath) {
  auto run = make_run(kAlchemyPipeline);
  run->render(1);
  const double before = channel_stats(run->read("ao", "ao")).mean;
  ParamValues params = run->config().passes[1].params;
  params.values[params.index_of("sigma")] = {3.0};
  params.values[params.index_of("samples")] = {4};  // compiled in: the pass is created anew
  run->set_params("ao", params);
  run->render(1);
  const double after = channel_stats(run->read("ao", "ao")).mean;
  EXPECT_LT(after, before - 0.05) << "a stronger intensity darkens the AO";
  EXPECT_EQ(run->config().passes[1].params.integer("samples"), 4);
}

TEST(TechniqueSwitch, OffersWhatTheInputsAllow) {
  auto run = make_run(kAlchemyPipeline);
  const std::vector<std::string> offered = ids(compatible_techniques(run->config(), 1, plugins()));
  for (const char* id : {"alchemy", "sao", "ue4", "mssao"})
    EXPECT_NE(std::find(offered.begin(), offered.end(), id), offered.end()) << id;
  EXPECT_EQ(std::find(offered.begin(), offered.end(), "blur"), offered.end()) << "blur computes no AO of its own";

  auto depth_only = make_run(R"(output: {width: 32, height: 32}
scene: corner
passes:
  - {name: gbuffer, plugin: gbuffer}
  - {name: ao, plugin: sao, inputs: {depth: gbuffer.depth}}
)");
  const std::vector<std::string> bases =
      ids(compatible_bases(with_technique(depth_only->config(), 1, *plugins().find("mssao"), plugins()), 1, plugins()));
  EXPECT_NE(std::find(bases.begin(), bases.end(), "alchemy"), bases.end()) << "normals can be wired from the G-buffer";
}

TEST(TechniqueSwitch, KeepsMatchingParametersAndRuns) {
  auto run = make_run(kAlchemyPipeline);
  const PipelineConfig ue4 = with_technique(run->config(), 1, *plugins().find("ue4"), plugins());
  EXPECT_EQ(ue4.passes[1].plugin, "ue4");
  EXPECT_FLOAT_EQ(ue4.passes[1].params.real("radius"), 0.7f) << "the radius id matches: kept";
  EXPECT_EQ(ue4.passes[1].params.integer("samples"), ParamValues::defaults(*plugins().find("ue4")).integer("samples"))
      << "alchemy's 8 samples are kept only where ue4 declares samples";

  const PipelineConfig wrapped = with_technique(run->config(), 1, *plugins().find("mssao"), plugins());
  ASSERT_TRUE(wrapped.passes[1].base);
  EXPECT_EQ(wrapped.passes[1].base->plugin, "alchemy") << "the old technique becomes the base";
  EXPECT_FLOAT_EQ(wrapped.passes[1].base->params.real("radius"), 0.7f);
  PipelineRun mssao(plugins(), wrapped);
  mssao.render(1);
  const Stats ao = channel_stats(mssao.read("blur", "ao"));
  EXPECT_GT(ao.max, 0.9f);
  EXPECT_LT(ao.min, 0.8f) << "the corner's crease is still found";

  const PipelineConfig sao = with_base(wrapped, 1, *plugins().find("sao"));
  EXPECT_EQ(sao.passes[1].base->plugin, "sao");
  EXPECT_FLOAT_EQ(sao.passes[1].base->params.real("radius"), 0.7f);
}

TEST(CarriedParams, ClampToTheNewRange) {
  const PluginDescriptor& alchemy = *plugins().find("alchemy");
  ParamValues old = ParamValues::defaults(alchemy);
  old.values[old.index_of("samples")] = {64};
  const ParamValues carried = carried_params(old, *plugins().find("sao"));
  const ParamInfo& samples = carried.plugin->params[carried.index_of("samples")];
  EXPECT_LE(carried.number("samples"), samples.max);
}

// The window's edits on a file read again: what it did not change keeps them, what it changed wins.
TEST(CarriedEdits, KeepWhatTheFileDidNotChangeAndNameWhatItOverrode) {
  const PipelineConfig loaded = reload(kAlchemyPipeline);
  PipelineConfig edited = loaded;
  ParamValues& params = edited.passes[1].params;
  params.values[params.index_of("radius")] = {0.3};
  params.values[params.index_of("sigma")] = {2.0};
  edited.camera.eye = {1, 2, 3};
  edited.width = 80;
  edited.height = 60;
  std::string changed = kAlchemyPipeline;
  changed.replace(changed.find("samples: 8"), 10, "samples: 6, sigma: 1.5");
  const CarriedEdits carried = carry_edits(loaded, edited, reload(changed));
  const ParamValues& result = carried.config.passes[1].params;
  EXPECT_DOUBLE_EQ(result.number("radius"), 0.3) << "an edit the file did not touch is kept";
  EXPECT_DOUBLE_EQ(result.number("sigma"), 1.5) << "the file's new value wins over the edit";
  EXPECT_EQ(result.integer("samples"), 6) << "the file's other changes apply";
  EXPECT_EQ(carried.config.camera.eye, glm::vec3(1, 2, 3));
  EXPECT_EQ(carried.config.width, 80);
  EXPECT_EQ(carried.dropped, std::vector<std::string>{"ao.sigma (the file now says 1.5)"});
}

TEST(CarriedEdits, KeepATechniqueSwitchWhileTheFileLeavesThePassAlone) {
  const PipelineConfig loaded = reload(kAlchemyPipeline);
  const PipelineConfig edited = with_technique(loaded, 1, *plugins().find("sao"), plugins());
  std::string blur_changed = kAlchemyPipeline;
  blur_changed.replace(blur_changed.find("plugin: blur,"), 13, "plugin: blur, params: {radius: 2},");
  const CarriedEdits kept = carry_edits(loaded, edited, reload(blur_changed));
  EXPECT_EQ(kept.config.passes[1].plugin, "sao");
  EXPECT_EQ(kept.config.passes[2].params.integer("radius"), 2);
  EXPECT_EQ(kept.dropped, std::vector<std::string>{});

  std::string ao_changed = kAlchemyPipeline;
  ao_changed.replace(ao_changed.find("radius: 0.7"), 11, "radius: 0.9");
  const CarriedEdits dropped = carry_edits(loaded, edited, reload(ao_changed));
  EXPECT_EQ(dropped.config.passes[1].plugin, "alchemy");
  EXPECT_EQ(dropped.dropped, std::vector<std::string>{"ao: the switch to sao (the file changed the pass)"});
}

// A drag sends a new size every frame: none is taken up until the window keeps one for kSettle.
TEST(RenderSize, FollowsTheWindowOnceADragSettles) {
  using namespace std::chrono_literals;
  RenderSize size({960, 540});
  RenderSize::Clock::time_point now{};
  for (int step = 1; step <= 20; ++step) {
    now += 16ms;
    EXPECT_EQ(size.update({960 + 16 * step, 540 + 9 * step}, now), std::nullopt) << "frame " << step << " of the drag";
  }
  now += RenderSize::kSettle - 1ms;
  EXPECT_EQ(size.update({1280, 720}, now), std::nullopt);
  now += 1ms;
  EXPECT_EQ(size.update({1280, 720}, now), std::optional<glm::ivec2>(glm::ivec2(1280, 720)));
  EXPECT_EQ(size.update({1280, 720}, now + 1s), std::nullopt) << "taken up once";

  size.set_fraction(0.5f);
  EXPECT_EQ(size.update({1280, 720}, now + 2s), std::nullopt);
  EXPECT_EQ(size.update({1280, 720}, now + 3s), std::optional<glm::ivec2>(glm::ivec2(640, 360)));
  size.set_fraction(0.0f);
  EXPECT_FLOAT_EQ(size.fraction(), 0.1f);
}

TEST(ComparisonTable, ReadsBothErrorsToThreeDecimals) {
  ErrorStats a, b;
  a.values[kRmse] = 0.123456;
  a.values[kSsim] = 0.98765;
  a.values[kBias] = -0.0304;
  b.values[kRmse] = 0.1004;
  b.values[kSsim] = 0.5;
  b.values[kBias] = 0.0121;
  const std::vector<ComparisonRow> rows = error_rows(a, b);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].label, "RMSE");
  EXPECT_EQ(rows[0].a, "0.123");
  EXPECT_EQ(rows[0].b, "0.100");
  EXPECT_EQ(rows[1].a, "0.988");
  EXPECT_EQ(rows[2].a, "-0.030");
  EXPECT_EQ(rows[2].b, "+0.012");
  EXPECT_EQ(error_rows(a, std::nullopt)[0].b, "...") << "B's error is not measured yet";
}

TEST(ComparisonTable, ListsThePassesOfBoth) {
  const auto history = [](std::vector<std::pair<std::string, double>> passes, double frame) {
    FrameTimings timings;
    timings.frame_ms = {frame};
    for (const auto& [name, ms] : passes) timings.passes.push_back({name, "p", {ms}, {ms}, {}});
    TimingHistory result;
    result.add(timings);
    return result;
  };
  const std::vector<ComparisonRow> rows = timing_rows(history({{"gbuffer", 1.5}, {"ao", 10.25}}, 12.0),
                                                      history({{"gbuffer", 1.25}, {"ao", 20.0}, {"blur", 3.0}}, 25.0));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].label, "frame");
  EXPECT_EQ(rows[0].a, "12.00");
  EXPECT_EQ(rows[2].label, "ao");
  EXPECT_EQ(rows[2].a, "10.25");
  EXPECT_EQ(rows[2].b, "20.00");
  EXPECT_EQ(rows[3].label, "blur");
  EXPECT_EQ(rows[3].a, "-") << "A has no blur";
  EXPECT_EQ(rows[3].b, "3.00");
  EXPECT_EQ(rows[1].b, "1.25");
  const std::vector<ComparisonRow> shared =
      timing_rows(history({{"gbuffer", 1.5}}, 2.0), history({{"gbuffer", 0.0}}, 1.0), {"gbuffer"});
  EXPECT_EQ(shared[1].b, "shared") << "B took A's G-buffer";
  EXPECT_EQ(shared[1].a, "1.50");
}

TEST(OrbitCamera, OrbitKeepsTheDistanceAndPanMovesBoth) {
  CameraConfig pose;
  pose.eye = {0, 0, 5};
  pose.target = {0, 0, 0};
  OrbitCamera camera(pose);
  camera.orbit({100.0f, 50.0f});
  EXPECT_NEAR(glm::length(camera.pose().eye), 5.0f, 1e-4f);
  EXPECT_GT(camera.pose().eye.y, 0.1f) << "dragging down raises the eye";
  EXPECT_LT(camera.pose().eye.x, -0.1f) << "dragging right turns the eye to the left";

  camera.set_pose(pose);
  camera.pan({10.0f, 0.0f}, 100.0f);
  const glm::vec3 moved = camera.pose().target;
  EXPECT_LT(moved.x, 0.0f) << "the scene follows the mouse";
  EXPECT_EQ(camera.pose().eye - camera.pose().target, pose.eye - pose.target);
  // 10 px of 100 at 60 degrees and 5 m: 10 * 2 * 5 * tan(30) / 100 metres.
  EXPECT_NEAR(moved.x, -0.57735f, 1e-4f);

  camera.set_pose(pose);
  camera.dolly(1.0f);
  EXPECT_NEAR(camera.pose().eye.z, 4.5f, 1e-5f);
  camera.fly({0, 0, 1});
  EXPECT_NEAR(camera.pose().eye.z, 3.5f, 1e-5f);
  EXPECT_NEAR(camera.pose().target.z, -1.0f, 1e-5f);
}

TEST(OrbitCamera, NeverFlipsOverThePole) {
  CameraConfig pose;
  pose.eye = {0, 0, 5};
  OrbitCamera camera(pose);
  camera.orbit({0.0f, 10000.0f});
  EXPECT_GT(camera.pose().eye.z, 0.0f);
  EXPECT_LT(camera.pose().eye.y, 5.0f);
  EXPECT_GT(camera.pose().eye.y, 4.9f);
}

TEST(ReferenceJob, TracesInTheBackgroundAndCancels) {
  auto run = make_run(kAlchemyPipeline);
  run->render(1);
  ReferenceJob job;
  job.start(reference_request(*run, {16, 0.7f, Falloff::None}, {}));
  std::optional<RunReference> result;
  for (int i = 0; i < 2000 && !result; ++i) {
    result = job.take_result();
    if (!result) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(result) << "a 64x48 trace of 16 rays finishes";
  EXPECT_FALSE(job.running());
  EXPECT_EQ(result->visibility.width, 64);
  const RunReference direct = reference_for_run(*run, {16, 0.7f, Falloff::None}, {});
  EXPECT_EQ(result->visibility.pixels, direct.visibility.pixels);
  result.reset();

  // About 800 M rays, a minute or more here: started again, the job stops it after its current row.
  job.start(reference_request(*run, {1 << 18, 0.7f, Falloff::None}, {}));
  const auto start = std::chrono::steady_clock::now();
  job.start(reference_request(*run, {16, 0.7f, Falloff::None}, {}));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15));
  for (int i = 0; i < 2000 && !result; ++i) {
    result = job.take_result();
    if (!result) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(result);
  EXPECT_EQ(result->settings.rays, 16) << "the cancelled trace left no result";
}

TEST(PixelRect, AWindowLessThePanelIsTheColumnsBesideItAndTheRowsAboveAndBelow) {
  const PixelRect window{0, 0, 1280, 720}, panel{8, 8, 408, 712};
  const std::vector<PixelRect> parts = subtract(window, panel);
  const std::vector<PixelRect> expected{{0, 0, 8, 720}, {408, 0, 1280, 720}, {8, 0, 408, 8}, {8, 712, 408, 720}};
  EXPECT_EQ(parts, expected);
  long area = 0;
  for (const PixelRect& part : parts) area += static_cast<long>(part.x1 - part.x0) * (part.y1 - part.y0);
  EXPECT_EQ(area, 1280L * 720 - 400L * 704);
}

TEST(PixelRect, AHoleOutsideLeavesTheRectWholeAndOneOverItLeavesNothing) {
  const PixelRect column{640, 0, 1280, 720};
  EXPECT_EQ(subtract(column, {8, 8, 408, 712}), std::vector<PixelRect>{column});
  EXPECT_TRUE(subtract(column, {600, -10, 1300, 800}).empty());
  EXPECT_EQ(subtract(column, {1200, 8, 1400, 712}),
            (std::vector<PixelRect>{{640, 0, 1200, 720}, {1200, 0, 1280, 8}, {1200, 712, 1280, 720}}));
}

}  // namespace
}  // namespace aolab::test
