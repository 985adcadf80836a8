// Every shipped config (configs/*.yaml, found by globbing: a new one is covered without editing
// this test) estimates the one AO the configs share, ray-traced visibility within 1 m, wherever it
// is pointed: at 320x180 on the default scene and on two views of tune's validation set, its final
// AO must stay within a bound of the reference and, on the default scene, keep the contact occlusion
// the reference has.
#include "reference/run_reference.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace aolab::test {
namespace {

namespace fs = std::filesystem;

// Few rays keep the first trace short; at 64 the reference's noise adds under 0.001 to the
// default scene's RMSE (0.0348 against 0.0343 with 256 rays, alchemy).
const ReferenceSettings kReference{64, 1.0f, Falloff::None};
constexpr double kContactSlack = 0.15;  // how much brighter than the truth's the 1st percentile may be
constexpr int kWarmupFrames = 3;        // as tune's evaluations: a temporal config accumulates

struct GuardView {
  std::string name;
  std::vector<std::string> overrides;
  double max_rmse;      // the final AO's RMSE against the reference
  bool checks_contact;  // the 1st percentile against the truth's
};

// The default scene's bounds are the issue's; the validation views' lie 6-9 % above the least
// accurate shipped config there (sao, 0.128 and 0.101), where the configs before one definition
// reached 0.156-0.237 and 0.130-0.164 (mssao, hbao). Contact is checked where the configs are framed:
// on forge/anvil the tuned mssao's 1st percentile is 0.152 above the truth's (docs/results.md).
const std::vector<GuardView>& guard_views() {
  static const std::vector<GuardView> views = {
      {"default", {}, 0.040, true},
      {"forge/anvil", {"scene=forge", "camera={view: anvil}"}, 0.135, false},
      {"creature/back", {"scene=creature", "camera={view: back}"}, 0.110, false},
  };
  return views;
}

std::vector<fs::path> shipped_configs() {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(AOLAB_SOURCE_DIR "/configs"))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The 1st percentile of the image's values where the reference has geometry.
double first_percentile(const Image& image, const Image& reference) {
  std::vector<float> values;
  for (std::size_t i = 0; i < reference.pixels.size(); ++i)
    if (reference.pixels[i] != kNoGeometry) values.push_back(image.pixels[i]);
  const auto rank = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 100);
  std::nth_element(values.begin(), rank, values.end());
  return *rank;
}

class ShippedConfig : public ::testing::TestWithParam<fs::path> {};

TEST_P(ShippedConfig, HoldsOnTheDefaultSceneAndTheValidationViews) {
  ensure_gl_context();
  // In the build folder, so the first test traces the references and the others read them.
  const fs::path cache = fs::path(AOLAB_CLI).parent_path() / "test-reference-cache";
  for (const GuardView& view : guard_views()) {
    std::vector<std::string> overrides = {"output.width=320", "output.height=180"};
    overrides.insert(overrides.end(), view.overrides.begin(), view.overrides.end());
    PipelineRun run(plugins(), load_pipeline(GetParam(), overrides, plugins(), builtin_scene_names()));
    run.render(1, kWarmupFrames);
    const RunReference reference = reference_for_run(run, kReference, cache);
    const Image final_ao = ao_images(run).back().visibility;
    const double rmse = compare_ao(reference.visibility, final_ao, geometry_mask(reference.visibility),
                                   &reference.depth)
                            .all[kRmse];
    EXPECT_LE(rmse, view.max_rmse) << view.name;
    if (!view.checks_contact) continue;
    const double truth = first_percentile(reference.visibility, reference.visibility);
    EXPECT_LE(first_percentile(final_ao, reference.visibility), truth + kContactSlack)
        << view.name << ": contact occlusion lost (the truth's 1st percentile is " << truth << ")";
  }
}

std::string config_name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string name = info.param.stem().string();
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedConfig, ::testing::ValuesIn(shipped_configs()), config_name);

}  // namespace
}  // namespace aolab::test
