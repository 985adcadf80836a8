// Jitter through the renderer and the reference, every technique through every stability measure
// at a small size, and the command's bad input.
#include "io/json.hpp"
#include "reference/pixel_geometry.hpp"
#include "reference/run_reference.hpp"
#include "stability/stability_cases.hpp"
#include "stability/stability_run.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

const std::string kFloor =
    "output: {width: 64, height: 36}\nscene: plane\ncamera: {view: oblique}\npasses:\n"
    "  - {name: gbuffer, plugin: gbuffer}\n"
    "  - {name: ao, plugin: sao, params: {radius: 1}, inputs: {depth: gbuffer.depth}}\n";

Image depth_of(PipelineRun& run) {
  run.render(1);
  return run.read("gbuffer", "depth");
}

TEST(Jitter, ShiftsTheGBufferByWholePixelsExactly) {
  auto still = make_run(kFloor);
  auto jittered = make_run(kFloor, {"camera.jitter_px=[0,1]"});
  const Image a = depth_of(*still), b = depth_of(*jittered);
  // One pixel up: row y + 1 of the jittered frame shows what row y showed.
  for (int y = 0; y + 1 < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (a.at(x, y) < 50) {
        ASSERT_NEAR(b.at(x, y + 1), a.at(x, y), 1e-4f * a.at(x, y)) << x << "," << y;
      }
}

TEST(Jitter, TheReferenceTracesTheJitteredPixelCentres) {
  auto still = make_run(kFloor);
  auto jittered = make_run(kFloor, {"camera.jitter_px=[0.5,-0.25]"});
  still->render(1);
  jittered->render(1);
  const PixelGeometry a(still->renderer().camera(), 64, 36), b(jittered->renderer().camera(), 64, 36);
  // The jittered pixel (x, y) looks where the still frame's (x - 0.5, y + 0.25) does; points at
  // one view depth lie on a plane, where pixel positions are linear.
  const glm::vec3 centre = a.position(10, 10, 1), left = a.position(9, 10, 1), up = a.position(10, 11, 1);
  const glm::vec3 expected = centre + 0.5f * (left - centre) + 0.25f * (up - centre);
  const glm::vec3 seen = b.position(10, 10, 1);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(seen[i], expected[i], 1e-5f) << "component " << i;
  const ReferenceSettings settings{4, 1.0f, Falloff::None};
  EXPECT_NE(reference_request(*still, settings, temp_dir()).cache_file,
            reference_request(*jittered, settings, temp_dir()).cache_file);
}

class StabilityOfEveryTechnique : public testing::TestWithParam<const char*> {};

// A ratio where the reference does not flicker at all, a flicker with no calm pixel, and every
// number of a measure that found no pixels at this size (thin poles a pixel wide never reproject).
bool may_be_empty(const Json& numbers, const std::string& name) {
  const std::string prefix = name.substr(0, name.rfind('.') + 1);
  return name.ends_with("ratio") || name.ends_with("calm_flicker") || numbers.at(prefix + "pixels") == 0;
}

void expect_numbers(const Json& numbers, const std::string& where) {
  ASSERT_TRUE(numbers.is_object()) << where;
  for (const auto& [name, number] : numbers.items()) {
    if (number.is_null() && may_be_empty(numbers, name)) continue;
    EXPECT_TRUE(number.is_number() && std::isfinite(number.get<double>())) << where << " " << name;
  }
}

TEST_P(StabilityOfEveryTechnique, RunsThroughEveryCaseWithFiniteNumbers) {
  setenv("AOLAB_CACHE_DIR", temp_dir().c_str(), 1);
  const fs::path out = temp_dir() / "stability";
  const CommandResult result = run_cli(std::string("stability " AOLAB_SOURCE_DIR "/configs/") + GetParam() +
                                       ".yaml --size 64x36 --frames 2 --rays 4 --radii 1 --no-report --out " +
                                       out.string());
  unsetenv("AOLAB_CACHE_DIR");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Json technique = read_json_file(out / "stability.json").at("techniques").at(0);
  expect_numbers(technique.at("jitter"), "jitter");
  expect_numbers(technique.at("orbit"), "orbit");
  std::vector<std::string> runs;
  for (const auto& [case_name, case_runs] : technique.at("cases").items())
    for (const auto& [run_name, numbers] : case_runs.items()) {
      runs.push_back(case_name + "-" + run_name);
      expect_numbers(numbers, runs.back());
    }
  EXPECT_EQ(runs, (std::vector<std::string>{"halo-edge", "halo-forge", "screen_edge-edge", "screen_edge-forge",
                                            "screen_edge-edge_guard_band", "screen_edge-forge_guard_band",
                                            "thin-front", "thin_occluder-poles", "grazing_floor-5deg", "grazing_floor-15deg",
                                            "grazing_floor-30deg", "radius-1", "banding-plane",
                                            "sky-plane"}));
  EXPECT_EQ(technique.at("cases").at("sky").at("plane").at("nonfinite"), 0);
  EXPECT_EQ(technique.at("cases").at("sky").at("plane").at("sky_not_one"), 0);
  EXPECT_TRUE(fs::exists(out / "stability.csv"));
  EXPECT_TRUE(fs::exists(out / "images" / GetParam() / "halo-edge.reference.png"));
}

PassConfig pass_of(const PluginDescriptor& plugin) {
  PassConfig pass;
  pass.name = pass.plugin = plugin.id;
  pass.descriptor = &plugin;
  return pass;
}

// By their declarations: a filter of the AO (a smoothing pass of any id, such as the blur) is left out.
TEST(StabilityLabel, NamesTheTechniqueAndWhatAccumulatesFramesOverItButNoFilter) {
  static constexpr SlotInfo kAo[] = {{"ao", Format::R16F, 1.0f, false, ""}};
  const PluginDescriptor smooth{.abi_version = kAbiVersion, .id = "smooth", .version = "1", .summary = "",
                                .params = nullptr, .param_count = 0, .inputs = kAo, .input_count = 1,
                                .outputs = kAo, .output_count = 1, .base_technique = false,
                                .create = nullptr, .destroy = nullptr};
  PipelineConfig accumulated;
  for (const char* id : {"gbuffer", "gtao", "temporal", "blur", "blend"})
    accumulated.passes.push_back(pass_of(*plugins().find(id)));
  accumulated.passes.insert(accumulated.passes.begin() + 3, pass_of(smooth));
  EXPECT_EQ(ao_plugins(accumulated), "temporal+gtao");
  PipelineConfig wrapped;
  for (const char* id : {"gbuffer", "mssao", "blur"}) wrapped.passes.push_back(pass_of(*plugins().find(id)));
  EXPECT_EQ(ao_plugins(wrapped), "mssao");
}

const std::string kStability = "stability " AOLAB_SOURCE_DIR "/configs/alchemy.yaml --size 32x18 --no-report";

// Progress counts a step per run, and per frame of an orbit where the case's data says it orbits.
TEST(StabilityCases, TheThinCaseCountsTheFramesOfItsOrbit) {
  auto run = make_run(kFloor);
  StabilitySettings settings;
  settings.frames = 5;
  for (const StabilityCase& stability_case : stability_cases(run->config(), {1.0f})) {
    const bool thin = stability_case.name == "thin";
    EXPECT_EQ(stability_case.orbits, thin) << stability_case.name;
    EXPECT_EQ(case_steps(stability_case, settings), (thin ? 6 : 1) * static_cast<int>(stability_case.runs.size()))
        << stability_case.name;
  }
}

TEST(StabilityCommand, BadInputFailsAtOnceWithOneLine) {
  const fs::path out = temp_dir();
  const CommandResult few = run_cli(kStability + " --frames 1 --out " + out.string());
  EXPECT_EQ(few.exit_code, 2);
  EXPECT_EQ(few.output, "aolab: --frames expects an integer from 2 to 1000, got '1'\n");
  const CommandResult zero = run_cli(kStability + " --radii 1,0,3 --out " + out.string());
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_EQ(zero.output, "aolab: --radii expects a finite number > 0, got '0'\n");
  const CommandResult sky = run_cli(kStability + " --scene plane --view oblique --set camera.target=[0,5,-4] --out " +
                                    out.string());
  EXPECT_EQ(sky.exit_code, 2);
  EXPECT_EQ(sky.output, "aolab: " AOLAB_SOURCE_DIR "/configs/alchemy.yaml: the view shows no geometry (scene plane): "
                        "nothing to measure; give --scene and --view of a view that shows some\n");
  EXPECT_FALSE(fs::exists(out / "stability.json"));
}

INSTANTIATE_TEST_SUITE_P(Stability, StabilityOfEveryTechnique,
                         testing::Values("alchemy", "sao", "ue4", "mssao", "gtao", "hbao", "ssao", "temporal", "vbao"));

}  // namespace
}  // namespace aolab::test
