// What every AO technique must do: the conformance suite over every base technique built, and
// how each estimator's radius acts, checked on the smallest scenes that show it.
#include "test_pipelines.hpp"
#include "test_support.hpp"

#include "check/conformance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace aolab::test {
namespace {

struct Technique {
  std::string name;
  std::string ao_pass;        // YAML of the AO pass, with {R} for its radius
  std::string radius_key;     // the --set key of that radius
  double radius;              // for the crease tests
  bool radius_falloff;        // the estimator fades occluders out at the radius, so more radius darkens
  std::vector<double> radii = {0.25, 0.75, 1.5};  // for that sweep: reaching past a 1 m box plateaus
};

std::ostream& operator<<(std::ostream& out, const Technique& technique) { return out << technique.name; }

const std::string kGeometry = "inputs: {depth: gbuffer.depth, normal: gbuffer.normal}";

const Technique kTechniques[] = {
    {"alchemy", "{name: ao, plugin: alchemy, params: {radius: {R}}, " + kGeometry + "}", "ao.radius", 1.0,
     false},
    {"sao", "{name: ao, plugin: sao, params: {radius: {R}}, inputs: {depth: gbuffer.depth}}", "ao.radius",
     1.0, true},
    {"mssao_alchemy", "{name: ao, plugin: mssao, base: {plugin: alchemy, params: {radius: {R}}}, " + kGeometry + "}",
     "ao.base.radius", 1.0, false},
    {"mssao_sao", "{name: ao, plugin: mssao, base: {plugin: sao, params: {radius: {R}}}, inputs: {depth: gbuffer.depth}}",
     "ao.base.radius", 1.0, true},
    {"ue4", "{name: ao, plugin: ue4, params: {radius: {R}}, " + kGeometry + "}", "ao.radius", 0.5, true,
     {0.25, 0.5, 1.0}},
    {"mssao_ue4", "{name: ao, plugin: mssao, base: {plugin: ue4, params: {radius: {R}}}, " + kGeometry + "}",
     "ao.base.radius", 0.5, true, {0.25, 0.5, 1.0}},
    {"gtao", "{name: ao, plugin: gtao, params: {radius: {R}}, " + kGeometry + "}", "ao.radius", 0.5, true,
     {0.25, 0.5, 1.0}},
    {"mssao_gtao", "{name: ao, plugin: mssao, base: {plugin: gtao, params: {radius: {R}}}, " + kGeometry + "}",
     "ao.base.radius", 0.5, true, {0.25, 0.5, 1.0}},
    {"vbao", "{name: ao, plugin: vbao, params: {radius: {R}}, " + kGeometry + "}", "ao.radius", 0.5, true,
     {0.25, 0.5, 1.0}},
    {"hbao", "{name: ao, plugin: hbao, params: {radius: {R}}, " + kGeometry + "}", "ao.radius", 0.5, true,
     {0.25, 1.0, 2.0}},
    {"mssao_hbao", "{name: ao, plugin: mssao, base: {plugin: hbao, params: {radius: {R}}}, " + kGeometry + "}",
     "ao.base.radius", 0.5, true, {0.25, 1.0, 2.0}},
    {"ssao", "{name: ao, plugin: ssao, params: {radius: {R}}, " + kGeometry + "}", "ao.radius", 1.0, true,
     {0.25, 1.0, 2.0}},
    {"mssao_ssao", "{name: ao, plugin: mssao, base: {plugin: ssao, params: {radius: {R}}}, " + kGeometry + "}",
     "ao.base.radius", 1.0, true, {0.25, 1.0, 2.0}},
    {"temporal_gtao",
     "{name: raw, plugin: gtao, params: {radius: {R}}, " + kGeometry +
         "}\n  - {name: ao, plugin: temporal, inputs: {ao: raw.ao, depth: gbuffer.depth}}",
     "raw.radius", 0.5, true, {0.25, 0.5, 1.0}},
};

std::string pipeline(const Technique& technique, const std::string& scene, const std::string& camera) {
  std::string ao = technique.ao_pass;
  ao.replace(ao.find("{R}"), 3, std::to_string(technique.radius));
  return "output: {width: 96, height: 64}\nscene: " + scene + "\ncamera: " + camera +
         "\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n  - " + ao + "\n";
}


class EveryTechnique : public ::testing::TestWithParam<Technique> {};

// Visibility around `point` on the box scene for each value of `key`.
std::vector<float> sweep(const Technique& technique, const std::string& key, const std::vector<double>& values,
                         glm::vec3 point) {
  std::vector<float> result;
  for (double value : values) {
    auto run = make_run(pipeline(technique, "box", kBoxView), {key + "=" + std::to_string(value)});
    run->render(1);
    result.push_back(window_mean(run->read("ao", "ao"), project(*run, point)));
  }
  return result;
}

TEST_P(EveryTechnique, RadiusActsAsTheEstimatorSays) {
  if (GetParam().radius_falloff) {
    // Floor 0.4 m in front of the box: out of reach of a small radius, more occluded as it grows.
    const std::vector<float> near_box = sweep(GetParam(), GetParam().radius_key, GetParam().radii, {0.0f, 0.0f, 0.9f});
    EXPECT_GT(near_box[0], 0.97f);
    EXPECT_GT(near_box[0], near_box[1] + 0.02f);
    EXPECT_GT(near_box[1], near_box[2] + 0.02f);
  } else {
    // Alchemy's 1/|v|^2 weight: a wider disk puts the taps on the wall farther up, so the crease
    // washes out as the radius grows (the study saw it past ~10 m).
    const std::vector<float> crease = sweep(GetParam(), GetParam().radius_key, {0.5, 2.0, 8.0}, {0.0f, 0.02f, 0.55f});
    EXPECT_LT(crease[0] + 0.02f, crease[1]);
    EXPECT_LT(crease[1] + 0.02f, crease[2]);
  }
}

INSTANTIATE_TEST_SUITE_P(Techniques, EveryTechnique, ::testing::ValuesIn(kTechniques),
                         [](const auto& info) { return info.param.name; });

// Every base technique the build made, whatever the folder it came from: `aolab check`'s suite.
std::vector<std::string> built_base_techniques() {
  std::vector<std::string> ids;
  for (const PluginRegistry::Entry& entry : plugins().entries())
    if (entry.descriptor->base_technique && entry.file.parent_path() == AOLAB_BUILD_PLUGIN_DIR)
      ids.emplace_back(entry.descriptor->id);
  return ids;
}

class BaseTechnique : public ::testing::TestWithParam<std::string> {};

TEST_P(BaseTechnique, PassesTheConformanceChecks) {
  ensure_gl_context();
  const std::vector<CheckResult> results = check_technique(plugins(), *plugins().find(GetParam()));
  EXPECT_GE(results.size(), 9u);
  for (const CheckResult& result : results) EXPECT_TRUE(result.passed) << result.name << ": " << result.measured;
}

INSTANTIATE_TEST_SUITE_P(Built, BaseTechnique, ::testing::ValuesIn(built_base_techniques()),
                         [](const auto& info) { return info.param; });

TEST(Sao, AllocatesNoNormalTarget) {
  auto run = make_run(pipeline(kTechniques[1], "box", kBoxView));
  run->render(1);
  for (const Renderer::Output& output : run->renderer().outputs()) EXPECT_NE(output.slot, "normal") << output.pass;
}

TEST(Sao, DepthPyramidKeepsTheImageAtLargeRadius) {
  // More levels change where far taps read, not what the estimator sees at the crease.
  auto coarse = make_run(pipeline(kTechniques[1], "box", kBoxView), {"ao.radius=4", "ao.levels=5"});
  auto fine = make_run(pipeline(kTechniques[1], "box", kBoxView), {"ao.radius=4", "ao.levels=1"});
  coarse->render(1);
  fine->render(1);
  EXPECT_NEAR(channel_stats(coarse->read("ao", "ao")).mean, channel_stats(fine->read("ao", "ao")).mean, 0.02);
}

TEST(Mssao, OneLevelReproducesItsBase) {
  for (const char* combine : {"weighted", "hoang_low"}) {
    auto wrapped = make_run(pipeline(kTechniques[2], "default", kWithSky), {"ao.levels=1", std::string("ao.combine=") + combine});
    auto base = make_run(pipeline(kTechniques[0], "default", kWithSky));
    wrapped->render(1);
    base->render(1);
    const Image a = wrapped->read("ao", "ao");
    const Image b = base->read("ao", "ao");
    float worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
    EXPECT_LT(worst, 1e-3f) << combine;  // both round through r16f once
  }
}

TEST(Mssao, CoarseLevelsAddOcclusion) {
  auto one = make_run(pipeline(kTechniques[2], "default", kWithSky), {"ao.levels=1"});
  auto five = make_run(pipeline(kTechniques[2], "default", kWithSky), {"ao.levels=5"});
  one->render(1);
  five->render(1);
  EXPECT_LT(channel_stats(five->read("ao", "ao")).mean, channel_stats(one->read("ao", "ao")).mean - 0.005);
}

TEST(Mssao, UpsamplingKeepsTheCoarseNormals) {
  // A coarse texel's normal travels octahedrally encoded in half floats beside its carry. The
  // means are the images of an upsampling that read the pyramid's normals themselves; a carry
  // without its normals (every coarse texel facing the camera) moves them by 2.2e-4 and 5.7e-4.
  for (const auto& [combine, mean] : {std::pair{"weighted", 0.963110}, std::pair{"hoang_low", 0.959545}}) {
    auto run = make_run(pipeline(kTechniques[2], "default", kWithSky), {std::string("ao.combine=") + combine});
    run->render(1);
    EXPECT_NEAR(channel_stats(run->read("ao", "ao")).mean, mean, 3e-5) << combine;
  }
}

TEST(Mssao, TimesEachLevel) {
  auto run = make_run(pipeline(kTechniques[2], "box", kBoxView), {"ao.levels=3"});
  run->render(1);
  const auto& sections = run->renderer().timings().passes[1].sections_ms;
  for (const char* name : {"pyramid", "level 0", "level 1", "level 2"}) EXPECT_EQ(sections.count(name), 1u) << name;
}

}  // namespace
}  // namespace aolab::test
