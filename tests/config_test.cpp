// Acceptance tests for pipeline configs: what a valid file loads to, what --set changes, and the
// exact error, with its file:line:column, for each way a config can be wrong.
#include "io/did_you_mean.hpp"
#include "pipeline/pipeline_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {
namespace {

// Test plugins, shaped like the real ones.

constexpr SlotInfo kGbufferOutputs[] = {
    {"depth", Format::R32F, 1.0f, false, "linear view depth"},
    {"normal", Format::RGBA16F, 1.0f, false, "view-space normal"},
    {"albedo", Format::RGBA8, 1.0f, false, "surface colour"},
    {"color", Format::RGBA8, 1.0f, false, "lit colour"},
};

constexpr const char* kSampleShapes[] = {"hemisphere", "sphere"};
constexpr ParamInfo kAlchemyParams[] = {
    {"radius", "Radius", ParamType::Float, 0.5, 0.01, 100, "m", ParamRole::Radius, "sampling radius"},
    {"samples", "Samples", ParamType::Int, 8, 1, 64, "", ParamRole::Cost, "samples per pixel"},
    {"mode", "Mode", ParamType::Enum, 0, 0, 1, "", ParamRole::Quality, "sample shape", kSampleShapes, 2},
};
constexpr SlotInfo kDepthAndNormal[] = {
    {"depth", Format::R32F, 1.0f, false, ""},
    {"normal", Format::RGBA16F, 1.0f, false, ""},
};
constexpr SlotInfo kAoOutput[] = {{"ao", Format::R16F, 1.0f, false, "occlusion"}};

constexpr ParamInfo kCrytekParams[] = {
    {"radius", "Radius", ParamType::Float, 0.5, 0.01, 10, "m", ParamRole::Radius, "sampling radius"},
    {"samples", "Samples", ParamType::Int, 8, 1, 32, "", ParamRole::Cost, "samples per pixel"},
};
constexpr SlotInfo kDepthAndOptionalNormal[] = {
    {"depth", Format::R32F, 1.0f, false, ""},
    {"normal", Format::RGBA16F, 1.0f, true, ""},
};

constexpr const char* kBlurModes[] = {"box", "bilateral"};
constexpr ParamInfo kBlurParams[] = {
    {"mode", "Mode", ParamType::Enum, 0, 0, 1, "", ParamRole::Quality, "filter", kBlurModes, 2},
};
constexpr SlotInfo kBlurInputs[] = {
    {"ao", Format::R16F, 1.0f, false, ""},
    {"depth", Format::R32F, 1.0f, true, "edge stops", {"mode", "bilateral"}},
};

// A base technique that takes its normals from an input or from depth, as alchemy does.
constexpr const char* kNormalSources[] = {"gbuffer", "depth"};
constexpr ParamInfo kChosenNormalParams[] = {
    {"radius", "Radius", ParamType::Float, 0.5, 0.01, 10, "m", ParamRole::Radius, "sampling radius"},
    {"normal", "Normal", ParamType::Enum, 0, 0, 1, "", ParamRole::Quality, "normal source", kNormalSources, 2},
};
constexpr SlotInfo kDepthAndChosenNormal[] = {
    {"depth", Format::R32F, 1.0f, false, ""},
    {"normal", Format::RGBA16F, 1.0f, true, "", {"normal", "gbuffer"}},
};

constexpr SlotInfo kBlendInputs[] = {
    {"ao", Format::R16F, 1.0f, false, ""},
    {"color", Format::RGBA8, 1.0f, false, ""},
};
constexpr SlotInfo kBlendOutputs[] = {{"color", Format::RGBA16F, 1.0f, false, ""}};

constexpr double kDefaultWeights[] = {0.5, 0.3, 0.2};
constexpr ParamInfo kMssaoParams[] = {
    {"levels", "Levels", ParamType::Int, 3, 1, 6, "", ParamRole::Cost, "resolution levels"},
    {"weights", "Weights", ParamType::FloatList, 0, 0, 1, "", ParamRole::Quality, "per-level weights", nullptr, 0, kDefaultWeights, 3},
    {"upsample_bilateral", "Bilateral upsampling", ParamType::Bool, 1, 0, 1, "", ParamRole::Quality, "edge-aware upsampling"},
};

constexpr SlotInfo kDepthInput[] = {{"depth", Format::R32F, 1.0f, false, ""}};
constexpr SlotInfo kHalfDepthOutput[] = {{"depth", Format::R32F, 0.5f, false, "half-resolution depth"}};

constexpr PluginDescriptor describe(const char* id, std::span<const ParamInfo> params, std::span<const SlotInfo> inputs,
                                    std::span<const SlotInfo> outputs, bool base_technique = false,
                                    bool wraps_base = false) {
  return {
      .abi_version = kAbiVersion,
      .id = id,
      .version = "1.0",
      .summary = "test plugin",
      .params = params.data(),
      .param_count = static_cast<std::uint32_t>(params.size()),
      .inputs = inputs.data(),
      .input_count = static_cast<std::uint32_t>(inputs.size()),
      .outputs = outputs.data(),
      .output_count = static_cast<std::uint32_t>(outputs.size()),
      .base_technique = base_technique,
      .create = nullptr,
      .destroy = nullptr,
      .wraps_base = wraps_base,
  };
}

const PluginDescriptor kGbuffer = describe("gbuffer", {}, {}, kGbufferOutputs);
const PluginDescriptor kAlchemy = describe("alchemy", kAlchemyParams, kDepthAndNormal, kAoOutput, true);
const PluginDescriptor kCrytek = describe("crytek", kCrytekParams, kDepthAndOptionalNormal, kAoOutput, true);
const PluginDescriptor kBlur = describe("blur", kBlurParams, kBlurInputs, kAoOutput);
const PluginDescriptor kBlend = describe("blend", {}, kBlendInputs, kBlendOutputs);
const PluginDescriptor kChosenNormal =
    describe("chosen_normal", kChosenNormalParams, kDepthAndChosenNormal, kAoOutput, true);
const PluginDescriptor kMssao = describe("mssao", kMssaoParams, kDepthAndOptionalNormal, kAoOutput, false, true);
const PluginDescriptor kHalfDepth = describe("half_depth", {}, kDepthInput, kHalfDepthOutput);

const std::vector<std::string> kScenes = {"default", "sponza", "cornell_box"};

// Line numbers below count from `output:` as line 1.
const std::string kValid = R"(output: {width: 1280, height: 720}
scene: default
camera: {eye: [6, 3.5, 7], target: [0, 0.6, 0], fov_y_deg: 50}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: alchemy
    params: {radius: 1.0, samples: 16}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - {name: blur, plugin: blur, inputs: {ao: ao.ao, depth: gbuffer.depth}, params: {mode: bilateral}}
  - {name: blend, plugin: blend, inputs: {ao: blur.ao, color: gbuffer.color}}
)";

// An MSSAO-style wrapper running alchemy as its base.
const std::string kWrapped = R"(output: {width: 640, height: 360}
camera: {eye: [0, 1, 5], target: [0, 0, 0], fov_y_deg: 60}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: mssao
    plugin: mssao
    params: {levels: 4, weights: [0.6, 0.4], upsample_bilateral: false}
    base: {plugin: alchemy, params: {radius: 2, samples: 4}}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - {name: blend, plugin: blend, inputs: {ao: mssao.ao, color: gbuffer.color}}
)";

// `yaml` with the first `from` replaced by `to`; `from` must be there.
std::string with(std::string yaml, std::string_view from, std::string_view to) {
  const std::size_t at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the test config";
  if (at != std::string::npos) yaml.replace(at, from.size(), to);
  return yaml;
}

class ConfigTest : public ::testing::Test {
 protected:
  ConfigTest() {
    for (const PluginDescriptor* plugin : {&kGbuffer, &kAlchemy, &kCrytek, &kChosenNormal, &kBlur, &kBlend, &kMssao, &kHalfDepth})
      plugins_.add(*plugin);
  }

  ~ConfigTest() override { std::filesystem::remove(file_); }

  PipelineConfig load(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
    std::ofstream(file_) << yaml;
    return load_pipeline(file_, overrides, plugins_, kScenes);
  }

  // What load() throws; a test failure if it loads.
  std::string error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
    try {
      load(yaml, overrides);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "the config loaded without an error";
    return "";
  }

  // "<file>:<line>:<column>" of the first `text` in `yaml` after the first `after`.
  std::string position(const std::string& yaml, std::string_view text, std::string_view after = "") const {
    const std::size_t offset = yaml.find(text, yaml.find(after) + after.size());
    EXPECT_NE(offset, std::string::npos) << "'" << text << "' is not in the test config";
    const std::size_t line_start = yaml.rfind('\n', offset) + 1;  // npos + 1 == 0 on the first line
    const auto line = 1 + std::count(yaml.begin(), yaml.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
    return file() + ":" + std::to_string(line) + ":" + std::to_string(offset - line_start + 1);
  }

  // The start of an error message about `text`.
  std::string at(const std::string& yaml, std::string_view text, std::string_view after = "") const {
    return position(yaml, text, after) + ": error: ";
  }

  std::string file() const { return file_.string(); }

  PluginRegistry plugins_;
  std::filesystem::path file_ =
      std::filesystem::path(::testing::TempDir()) /
      (std::string("aolab_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml");
};

// Valid configs

TEST_F(ConfigTest, LoadsEveryValueOfAValidConfig) {
  const PipelineConfig config = load(kValid);
  EXPECT_EQ(config.file, file_);
  EXPECT_EQ(config.width, 1280);
  EXPECT_EQ(config.height, 720);
  EXPECT_EQ(config.scene, "default");
  EXPECT_EQ(config.camera.eye, glm::vec3(6, 3.5f, 7));
  EXPECT_EQ(config.camera.target, glm::vec3(0, 0.6f, 0));
  EXPECT_EQ(config.camera.fov_y_deg, 50.0f);
  ASSERT_EQ(config.passes.size(), 4u);
  EXPECT_EQ(config.passes[0].name, "gbuffer");
  EXPECT_EQ(config.passes[3].name, "blend");

  const PassConfig& ao = config.passes[1];
  EXPECT_EQ(ao.name, "ao");
  EXPECT_EQ(ao.plugin, "alchemy");
  EXPECT_EQ(ao.descriptor, &kAlchemy);
  EXPECT_EQ(ao.params.plugin, &kAlchemy);
  EXPECT_DOUBLE_EQ(ao.params.number("radius"), 1.0);
  EXPECT_EQ(ao.params.integer("samples"), 16);
  EXPECT_EQ(ao.params.choice("mode"), "hemisphere");  // the default
  EXPECT_FALSE(ao.base.has_value());
  EXPECT_EQ(ao.location.str(), file() + ":6:5");

  ASSERT_EQ(ao.inputs.size(), 2u);
  EXPECT_EQ(ao.inputs[0].slot, "depth");
  EXPECT_EQ(ao.inputs[0].pass, "gbuffer");
  EXPECT_EQ(ao.inputs[0].output, "depth");
  EXPECT_EQ(ao.inputs[0].location.str(), position(kValid, "gbuffer.depth"));
  EXPECT_EQ(ao.inputs[1].slot, "normal");
  EXPECT_EQ(ao.inputs[1].output, "normal");

  EXPECT_EQ(config.passes[2].params.choice("mode"), "bilateral");
}

TEST_F(ConfigTest, OptionalCameraValuesDefault) {
  const CameraConfig camera = load(kValid).camera;
  EXPECT_EQ(camera.up, glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(camera.near, 0.1f);
  EXPECT_FLOAT_EQ(camera.far, 100.0f);
}

TEST_F(ConfigTest, OptionalCameraValuesRead) {
  const CameraConfig camera =
      load(with(kValid, "fov_y_deg: 50", "fov_y_deg: 50, up: [0, 0, 1], near: 0.5, far: 40")).camera;
  EXPECT_EQ(camera.up, glm::vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(camera.near, 0.5f);
  EXPECT_FLOAT_EQ(camera.far, 40.0f);
}

TEST_F(ConfigTest, SceneDefaultsWhenAbsent) {
  EXPECT_EQ(load(with(kValid, "scene: default\n", "")).scene, "default");
  EXPECT_EQ(load(with(kValid, "scene: default", "scene: sponza")).scene, "sponza");
}

TEST_F(ConfigTest, UnsetParametersKeepTheirDefaults) {
  const PipelineConfig config = load(with(kValid, "    params: {radius: 1.0, samples: 16}\n", ""));
  EXPECT_DOUBLE_EQ(config.passes[1].params.number("radius"), 0.5);
  EXPECT_EQ(config.passes[1].params.integer("samples"), 8);
}

TEST_F(ConfigTest, ReadsBoolListAndBaseParameters) {
  const PassConfig mssao = load(kWrapped).passes[1];
  EXPECT_EQ(mssao.params.integer("levels"), 4);
  EXPECT_EQ(mssao.params.list("weights"), (std::vector<double>{0.6, 0.4}));
  EXPECT_FALSE(mssao.params.flag("upsample_bilateral"));
  ASSERT_TRUE(mssao.base.has_value());
  EXPECT_EQ(mssao.base->plugin, "alchemy");
  EXPECT_EQ(mssao.base->params.plugin, &kAlchemy);
  EXPECT_DOUBLE_EQ(mssao.base->params.number("radius"), 2.0);
  EXPECT_EQ(mssao.base->params.integer("samples"), 4);
  EXPECT_EQ(mssao.base->params.choice("mode"), "hemisphere");
}

TEST_F(ConfigTest, OptionalInputMayStayUnbound) {
  const std::string box = with(kValid, "params: {mode: bilateral}", "params: {mode: box}");
  const PipelineConfig config = load(with(box, "inputs: {ao: ao.ao, depth: gbuffer.depth}", "inputs: {ao: ao.ao}"));
  EXPECT_EQ(config.passes[2].inputs.size(), 1u);
}

TEST_F(ConfigTest, PassesMayReadPassesListedLater) {
  const std::string yaml = R"(output: {width: 64, height: 64}
camera: {eye: [0, 0, 5], target: [0, 0, 0], fov_y_deg: 60}
passes:
  - {name: blur, plugin: blur, inputs: {ao: ao.ao}}
  - {name: ao, plugin: crytek, inputs: {depth: gbuffer.depth}}
  - {name: gbuffer, plugin: gbuffer}
  - {name: blend, plugin: blend, inputs: {ao: blur.ao, color: gbuffer.color}}
)";
  EXPECT_EQ(load(yaml).passes.size(), 4u);
}

// --set overrides that load

TEST_F(ConfigTest, OverrideParameterShorthand) {
  EXPECT_DOUBLE_EQ(load(kValid, {"ao.radius=2"}).passes[1].params.number("radius"), 2.0);
}

TEST_F(ConfigTest, OverrideParameterByFullPath) {
  EXPECT_EQ(load(kValid, {"ao.params.samples=32"}).passes[1].params.integer("samples"), 32);
}

TEST_F(ConfigTest, OverrideEnumStoresTheChoiceIndex) {
  const PipelineConfig config = load(kValid, {"ao.mode=sphere", "blur.mode=box"});
  EXPECT_EQ(config.passes[1].params.number("mode"), 1.0);
  EXPECT_EQ(config.passes[2].params.number("mode"), 0.0);
}

TEST_F(ConfigTest, OverrideOutputSize) {
  const PipelineConfig config = load(kValid, {"output.width=640", "output.height=360"});
  EXPECT_EQ(config.width, 640);
  EXPECT_EQ(config.height, 360);
}

TEST_F(ConfigTest, OverrideCameraFields) {
  const CameraConfig camera = load(kValid, {"camera.eye=[0,2,5]", "camera.near=0.5", "camera.fov_y_deg=35"}).camera;
  EXPECT_EQ(camera.eye, glm::vec3(0, 2, 5));
  EXPECT_FLOAT_EQ(camera.near, 0.5f);
  EXPECT_FLOAT_EQ(camera.fov_y_deg, 35.0f);
}

TEST_F(ConfigTest, OverrideCameraJitter) {
  EXPECT_EQ(load(kValid).camera.jitter_px, glm::vec2(0, 0));
  EXPECT_EQ(load(kValid, {"camera.jitter_px=[0.25,-0.5]"}).camera.jitter_px, glm::vec2(0.25f, -0.5f));
  EXPECT_EQ(error(kValid, {"camera.jitter_px=[1.5,0]"}),
            "--set camera.jitter_px=[1.5,0]: error: camera.jitter_px[0] = 1.5 is out of range [-1, 1] px");
  EXPECT_EQ(error(kValid, {"camera.jitter_px=0.5"}),
            "--set camera.jitter_px=0.5: error: camera.jitter_px must be a list of 2 numbers, got '0.5'");
}

TEST_F(ConfigTest, OverrideScene) { EXPECT_EQ(load(kValid, {"scene=cornell_box"}).scene, "cornell_box"); }

TEST_F(ConfigTest, OverridePluginSwapsTheTechnique) {
  const PassConfig ao = load(kValid, {"ao.plugin=crytek"}).passes[1];
  EXPECT_EQ(ao.plugin, "crytek");
  EXPECT_EQ(ao.descriptor, &kCrytek);
  EXPECT_EQ(ao.params.plugin, &kCrytek);
  EXPECT_DOUBLE_EQ(ao.params.number("radius"), 1.0);
}

TEST_F(ConfigTest, OverrideInput) {
  const PipelineConfig config = load(kValid, {"blend.inputs.ao=ao.ao"});
  EXPECT_EQ(config.passes[3].inputs[0].pass, "ao");
  EXPECT_EQ(config.passes[3].inputs[0].location.str(), "--set blend.inputs.ao=ao.ao");
}

TEST_F(ConfigTest, OverrideBasePluginAndParameters) {
  const PassConfig mssao =
      load(kWrapped, {"mssao.base.plugin=crytek", "mssao.base.radius=3", "mssao.base.params.samples=20"}).passes[1];
  EXPECT_EQ(mssao.base->plugin, "crytek");
  EXPECT_DOUBLE_EQ(mssao.base->params.number("radius"), 3.0);
  EXPECT_EQ(mssao.base->params.integer("samples"), 20);
}

TEST_F(ConfigTest, OverrideListParameter) {
  EXPECT_EQ(load(kWrapped, {"mssao.weights=[0.25, 0.75]"}).passes[1].params.list("weights"),
            (std::vector<double>{0.25, 0.75}));
}

TEST_F(ConfigTest, OverrideAddsKeysTheFileLacks) {
  const std::string yaml = with(kValid, "    params: {radius: 1.0, samples: 16}\n", "");
  const PipelineConfig config = load(yaml, {"ao.samples=4", "gbuffer.inputs={}"});
  EXPECT_EQ(config.passes[1].params.integer("samples"), 4);
}

TEST_F(ConfigTest, LaterOverrideWins) {
  EXPECT_DOUBLE_EQ(load(kValid, {"ao.radius=2", "ao.radius=3"}).passes[1].params.number("radius"), 3.0);
}

TEST_F(ConfigTest, OverrideInsideAnOverriddenMap) {
  const PipelineConfig config = load(kValid, {"output={width: 10, height: 20}", "output.width=30"});
  EXPECT_EQ(config.width, 30);
  EXPECT_EQ(config.height, 20);
}

// File and YAML errors

TEST_F(ConfigTest, MissingFile) {
  const std::filesystem::path missing = std::filesystem::path(::testing::TempDir()) / "aolab_no_such_config.yaml";
  try {
    load_pipeline(missing, {}, plugins_, kScenes);
    FAIL() << "loaded a file that does not exist";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": error: cannot read file");
    EXPECT_EQ(e.message(), "cannot read file");
  }
}

TEST_F(ConfigTest, DirectoryIsNotAConfig) {
  try {
    load_pipeline(::testing::TempDir(), {}, plugins_, kScenes);
    FAIL() << "loaded a directory";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), ::testing::TempDir() + ": error: cannot read file");
  }
}

TEST_F(ConfigTest, YamlSyntaxError) {
  const std::string yaml = with(kValid, "eye: [6, 3.5, 7]", "eye: [6, 3.5, 7");
  // The '}' closing the camera map is where the open list turns out to be unclosed.
  EXPECT_EQ(error(yaml), file() + ":3:61: error: YAML syntax error: illegal flow end");
}

TEST_F(ConfigTest, EmptyFile) { EXPECT_EQ(error(""), file() + ": error: the config must be a map, got nothing"); }

TEST_F(ConfigTest, TopLevelMustBeAMap) {
  EXPECT_EQ(error("- gbuffer\n- blend\n"), file() + ":1:1: error: the config must be a map, got a list of 2");
}

// Top level

TEST_F(ConfigTest, UnknownTopLevelKeySuggestsTheClosest) {
  const std::string yaml = with(kValid, "passes:", "pases:");
  EXPECT_EQ(error(yaml), at(yaml, "pases") + "unknown key 'pases' (did you mean 'passes'?)");
}

TEST_F(ConfigTest, UnknownKeyFarFromAnyGetsNoSuggestion) {
  const std::string yaml = kValid + "lighting: sun\n";
  EXPECT_EQ(error(yaml), at(yaml, "lighting") + "unknown key 'lighting'");
}

TEST_F(ConfigTest, MissingRequiredTopLevelKey) {
  const std::string yaml = with(kValid, "camera: {eye: [6, 3.5, 7], target: [0, 0.6, 0], fov_y_deg: 50}\n", "");
  EXPECT_EQ(error(yaml), file() + ":1:1: error: missing required key 'camera'");
}

TEST_F(ConfigTest, DuplicateKey) {
  const std::string yaml = kValid + "scene: sponza\n";
  EXPECT_EQ(error(yaml), file() + ":12:1: error: duplicate key 'scene'");
}

// output

TEST_F(ConfigTest, OutputSizeMustBeAnInteger) {
  const std::string yaml = with(kValid, "width: 1280", "width: 12.5");
  EXPECT_EQ(error(yaml), file() + ":1:17: error: output.width must be an integer, got '12.5'");
}

TEST_F(ConfigTest, OutputSizeMustBeANumber) {
  const std::string yaml = with(kValid, "height: 720", "height: tall");
  EXPECT_EQ(error(yaml), at(yaml, "tall") + "output.height must be an integer, got 'tall'");
}

TEST_F(ConfigTest, OutputSizeOutOfRange) {
  const std::string too_big = with(kValid, "width: 1280", "width: 20000");
  EXPECT_EQ(error(too_big), at(too_big, "20000") + "output.width = 20000 is out of range [1, 16384]");
  const std::string zero = with(kValid, "height: 720", "height: 0");
  EXPECT_EQ(error(zero), at(zero, "0", "height: ") + "output.height = 0 is out of range [1, 16384]");
}

TEST_F(ConfigTest, UnknownOutputKey) {
  const std::string yaml = with(kValid, "height: 720", "hieght: 720");
  EXPECT_EQ(error(yaml), at(yaml, "hieght") + "unknown key 'output.hieght' (did you mean 'height'?)");
}

TEST_F(ConfigTest, GuardBandDefaultsToNoneAndReads) {
  EXPECT_EQ(load(kValid).guard_band, 0.0);
  EXPECT_EQ(load(with(kValid, "height: 720", "height: 720, guard_band: 0.1")).guard_band, 0.1);
  EXPECT_EQ(load(kValid, {"output.guard_band=0.5"}).guard_band, 0.5);
}

TEST_F(ConfigTest, GuardBandOutOfRangeOrNotANumber) {
  const std::string too_wide = with(kValid, "height: 720", "height: 720, guard_band: 0.7");
  EXPECT_EQ(error(too_wide),
            at(too_wide, "0.7") + "output.guard_band = 0.7 is out of range [0, 0.5] of the width and height per side");
  EXPECT_EQ(error(kValid, {"output.guard_band=-0.1"}),
            "--set output.guard_band=-0.1: error: output.guard_band = -0.1 is out of range [0, 0.5] of the width and "
            "height per side");
  EXPECT_EQ(error(kValid, {"output.guard_band=wide"}),
            "--set output.guard_band=wide: error: output.guard_band must be a number, got 'wide'");
}

TEST_F(ConfigTest, MissingOutputHeight) {
  const std::string yaml = with(kValid, "{width: 1280, height: 720}", "{width: 1280}");
  EXPECT_EQ(error(yaml), file() + ":1:9: error: missing required key 'output.height'");
}

TEST_F(ConfigTest, OutputMustBeAMap) {
  const std::string yaml = with(kValid, "{width: 1280, height: 720}", "1280x720");
  EXPECT_EQ(error(yaml), at(yaml, "1280x720") + "output must be a map, got '1280x720'");
}

// camera

TEST_F(ConfigTest, CameraVectorNeedsThreeNumbers) {
  const std::string yaml = with(kValid, "[6, 3.5, 7]", "[6, 3.5]");
  EXPECT_EQ(error(yaml), file() + ":3:15: error: camera.eye must be a list of 3 numbers, got a list of 2");
}

TEST_F(ConfigTest, CameraVectorMustBeAList) {
  const std::string yaml = with(kValid, "target: [0, 0.6, 0]", "target: origin");
  EXPECT_EQ(error(yaml), at(yaml, "origin") + "camera.target must be a list of 3 numbers, got 'origin'");
}

TEST_F(ConfigTest, CameraVectorElementMustBeANumber) {
  const std::string yaml = with(kValid, "[6, 3.5, 7]", "[6, high, 7]");
  EXPECT_EQ(error(yaml), at(yaml, "high") + "camera.eye[1] must be a number, got 'high'");
}

TEST_F(ConfigTest, FieldOfViewMustBeInsideTheOpenRange) {
  for (const char* fov : {"0", "180", "-5"}) {
    const std::string yaml = with(kValid, "fov_y_deg: 50", std::string("fov_y_deg: ") + fov);
    EXPECT_EQ(error(yaml),
              file() + ":3:60: error: camera.fov_y_deg = " + fov + " must be between 0 and 180 degrees, exclusive");
  }
}

TEST_F(ConfigTest, MissingFieldOfView) {
  const std::string yaml = with(kValid, ", fov_y_deg: 50", "");
  EXPECT_EQ(error(yaml), file() + ":3:9: error: missing required key 'camera.fov_y_deg'");
}

TEST_F(ConfigTest, NearMustBePositive) {
  const std::string yaml = with(kValid, "fov_y_deg: 50", "fov_y_deg: 50, near: 0");
  EXPECT_EQ(error(yaml), at(yaml, "0", "near: ") + "camera.near = 0 must be greater than 0");
}

TEST_F(ConfigTest, FarMustBeBeyondNear) {
  const std::string yaml = with(kValid, "fov_y_deg: 50", "fov_y_deg: 50, near: 1, far: 0.5");
  EXPECT_EQ(error(yaml), at(yaml, "0.5", "far: ") + "camera.far (0.5) must be greater than camera.near (1)");
}

TEST_F(ConfigTest, FarMustBeBeyondTheDefaultNear) {
  const std::string yaml = with(kValid, "fov_y_deg: 50", "fov_y_deg: 50, far: 0.05");
  EXPECT_EQ(error(yaml), at(yaml, "0.05", "far: ") + "camera.far (0.05) must be greater than camera.near (0.1)");
}

TEST_F(ConfigTest, NearBeyondTheDefaultFar) {
  const std::string yaml = with(kValid, "fov_y_deg: 50", "fov_y_deg: 50, near: 500");
  EXPECT_EQ(error(yaml), at(yaml, "500", "near: ") + "camera.far (100) must be greater than camera.near (500)");
}

TEST_F(ConfigTest, CameraMustLookSomewhere) {
  const std::string yaml = with(kValid, "target: [0, 0.6, 0]", "target: [6, 3.5, 7]");
  EXPECT_EQ(error(yaml), file() + ":3:36: error: camera.target must differ from camera.eye");
}

TEST_F(ConfigTest, CameraUpMustNotBeParallelToTheView) {
  const std::string yaml = with(kValid, "target: [0, 0.6, 0]", "target: [6, 0, 7]");
  EXPECT_EQ(error(yaml), file() + ":3:9: error: camera.up must be non-zero and not parallel to the view direction");
}

TEST_F(ConfigTest, UnknownCameraKeySuggestsByPrefix) {
  const std::string yaml = with(kValid, "fov_y_deg: 50", "fov: 50");
  EXPECT_EQ(error(yaml), at(yaml, "fov") + "unknown key 'camera.fov' (did you mean 'fov_y_deg'?)");
}

// scene

TEST_F(ConfigTest, UnknownSceneSuggestsAndListsTheScenes) {
  const std::string yaml = with(kValid, "scene: default", "scene: sponz");
  EXPECT_EQ(error(yaml), file() +
                             ":2:8: error: unknown scene 'sponz' (did you mean 'sponza'?); the scenes are default, "
                             "sponza, cornell_box");
}

TEST_F(ConfigTest, UnknownSceneFarFromAny) {
  const std::string yaml = with(kValid, "scene: default", "scene: forest");
  EXPECT_EQ(error(yaml), at(yaml, "forest") + "unknown scene 'forest'; the scenes are default, sponza, cornell_box");
}

// passes

const std::string kHeader = R"(output: {width: 64, height: 64}
camera: {eye: [0, 0, 5], target: [0, 0, 0], fov_y_deg: 60}
)";

TEST_F(ConfigTest, PassesMustBeAList) {
  const std::string yaml = kHeader + "passes: {gbuffer: gbuffer}\n";
  EXPECT_EQ(error(yaml), file() + ":3:9: error: passes must be a list, got a map");
}

TEST_F(ConfigTest, PassesMustNotBeEmpty) {
  const std::string yaml = kHeader + "passes: []\n";
  EXPECT_EQ(error(yaml), file() + ":3:9: error: passes must list at least one pass");
}

TEST_F(ConfigTest, PassMustBeAMap) {
  const std::string yaml = kHeader + "passes:\n  - gbuffer\n";
  EXPECT_EQ(error(yaml), file() + ":4:5: error: passes[0] must be a map, got 'gbuffer'");
}

TEST_F(ConfigTest, PassNeedsAName) {
  const std::string yaml = with(kValid, "{name: gbuffer, plugin: gbuffer}", "{plugin: gbuffer}");
  EXPECT_EQ(error(yaml), file() + ":5:5: error: missing required key 'passes[0].name'");
}

TEST_F(ConfigTest, PassNameMustBeAnIdentifier) {
  for (const char* name : {"2ao", "my-ao", "a o"}) {
    const std::string yaml = with(kValid, "name: ao", std::string("name: ") + name);
    EXPECT_EQ(error(yaml), at(yaml, name) + "passes[1].name = '" + name +
                               "' is not a valid pass name: use letters, digits and '_', not starting with a digit");
  }
}

TEST_F(ConfigTest, DuplicatePassName) {
  const std::string yaml = with(kValid, "{name: blur", "{name: ao");
  EXPECT_EQ(error(yaml), file() + ":10:5: error: duplicate pass name 'ao', first used at " + file() + ":6:5");
}

TEST_F(ConfigTest, UnknownPassKeySuggestsTheClosest) {
  const std::string yaml = with(kValid, "params: {radius", "parms: {radius");
  EXPECT_EQ(error(yaml), file() + ":8:5: error: unknown key 'ao.parms' (did you mean 'params'?)");
}

TEST_F(ConfigTest, PassNeedsAPlugin) {
  const std::string yaml = with(kValid, "    plugin: alchemy\n", "");
  EXPECT_EQ(error(yaml), file() + ":6:5: error: missing required key 'ao.plugin'");
}

TEST_F(ConfigTest, UnknownPluginSuggestsARegisteredOne) {
  const std::string yaml = with(kValid, "plugin: alchemy", "plugin: alchemi");
  EXPECT_EQ(error(yaml), file() + ":7:13: error: unknown plugin 'alchemi' in ao.plugin (did you mean 'alchemy'?)");
}

TEST_F(ConfigTest, UnknownPluginFarFromAny) {
  const std::string yaml = with(kValid, "plugin: alchemy", "plugin: hbao");
  EXPECT_EQ(error(yaml), at(yaml, "hbao") + "unknown plugin 'hbao' in ao.plugin");
}

// params

TEST_F(ConfigTest, UnknownParameterSuggestsTheClosest) {
  const std::string yaml = with(kValid, "radius: 1.0", "radus: 1.0");
  EXPECT_EQ(error(yaml),
            file() + ":8:14: error: unknown parameter 'ao.radus' of plugin 'alchemy' (did you mean 'radius'?)");
}

TEST_F(ConfigTest, FloatParameterMustBeANumber) {
  const std::string yaml = with(kValid, "radius: 1.0", "radius: big");
  EXPECT_EQ(error(yaml), at(yaml, "big") + "ao.radius must be a number, got 'big'");
}

TEST_F(ConfigTest, FloatParameterRejectsNonFiniteNumbers) {
  const std::string yaml = with(kValid, "radius: 1.0", "radius: nan");
  EXPECT_EQ(error(yaml), at(yaml, "nan") + "ao.radius must be a number, got 'nan'");
}

TEST_F(ConfigTest, FloatParameterOutOfRangeShowsRangeAndUnit) {
  const std::string yaml = with(kValid, "radius: 1.0", "radius: 500");
  EXPECT_EQ(error(yaml), file() + ":8:22: error: ao.radius = 500 is out of range [0.01, 100] m");
}

TEST_F(ConfigTest, ParameterRangeIsInclusive) {
  EXPECT_DOUBLE_EQ(load(with(kValid, "radius: 1.0", "radius: 100")).passes[1].params.number("radius"), 100.0);
  EXPECT_DOUBLE_EQ(load(with(kValid, "radius: 1.0", "radius: 0.01")).passes[1].params.number("radius"), 0.01);
}

TEST_F(ConfigTest, IntParameterRejectsFractions) {
  const std::string yaml = with(kValid, "samples: 16", "samples: 2.5");
  EXPECT_EQ(error(yaml), at(yaml, "2.5") + "ao.samples must be an integer, got '2.5'");
}

TEST_F(ConfigTest, IntParameterOutOfRange) {
  const std::string yaml = with(kValid, "samples: 16", "samples: 65");
  EXPECT_EQ(error(yaml), at(yaml, "65") + "ao.samples = 65 is out of range [1, 64]");
}

TEST_F(ConfigTest, EnumParameterListsChoicesAndSuggests) {
  const std::string yaml = with(kValid, "mode: bilateral", "mode: bilateal");
  EXPECT_EQ(error(yaml), at(yaml, "bilateal") +
                             "blur.mode must be one of box, bilateral, got 'bilateal' (did you mean 'bilateral'?)");
}

TEST_F(ConfigTest, EnumParameterMustBeAName) {
  const std::string yaml = with(kValid, "mode: bilateral", "mode: 1");
  EXPECT_EQ(error(yaml), at(yaml, "1", "mode: ") + "blur.mode must be one of box, bilateral, got '1'");
}

TEST_F(ConfigTest, BoolParameterMustBeTrueOrFalse) {
  const std::string yaml = with(kWrapped, "upsample_bilateral: false", "upsample_bilateral: yes");
  EXPECT_EQ(error(yaml), at(yaml, "yes") + "mssao.upsample_bilateral must be true or false, got 'yes'");
}

TEST_F(ConfigTest, ListParameterMustBeAList) {
  const std::string yaml = with(kWrapped, "weights: [0.6, 0.4]", "weights: 0.6");
  EXPECT_EQ(error(yaml), at(yaml, "0.6", "weights: ") + "mssao.weights must be a list of numbers, got '0.6'");
}

TEST_F(ConfigTest, ListParameterElementsAreRangeChecked) {
  const std::string yaml = with(kWrapped, "weights: [0.6, 0.4]", "weights: [0.6, 2]");
  EXPECT_EQ(error(yaml), at(yaml, "2", "weights: [0.6, ") + "mssao.weights[1] = 2 is out of range [0, 1]");
}

TEST_F(ConfigTest, ParamsMustBeAMap) {
  const std::string yaml = with(kValid, "params: {radius: 1.0, samples: 16}", "params: [1.0, 16]");
  EXPECT_EQ(error(yaml), file() + ":8:13: error: ao.params must be a map, got a list of 2");
}

TEST_F(ConfigTest, ParametersOfAnotherPluginAreUnknown) {
  const std::string yaml =
      with(kValid, "{name: blend, plugin: blend,", "{name: blend, plugin: blend, params: {mode: box},");
  EXPECT_EQ(error(yaml), at(yaml, "mode: box") + "unknown parameter 'blend.mode' of plugin 'blend'");
}

// base

TEST_F(ConfigTest, BasePluginMustBeABaseTechnique) {
  const std::string yaml = with(kWrapped, "base: {plugin: alchemy", "base: {plugin: blur");
  EXPECT_EQ(error(yaml),
            at(yaml, "blur") +
                "plugin 'blur' in mssao.base.plugin is not a base technique, so it cannot run inside another pass");
}

TEST_F(ConfigTest, AWrapperNeedsABase) {
  const std::string yaml = with(kWrapped, "    base: {plugin: alchemy, params: {radius: 2, samples: 4}}\n", "");
  EXPECT_EQ(error(yaml), at(yaml, "name: mssao") +
                             "plugin 'mssao' of pass 'mssao' runs a base technique: add base: {plugin: ..., params: {...}}");
}

TEST_F(ConfigTest, OnlyAWrapperTakesABase) {
  const std::string yaml = with(kValid, "    plugin: alchemy\n", "    plugin: alchemy\n    base: {plugin: alchemy}\n");
  EXPECT_EQ(error(yaml), at(yaml, "{plugin: alchemy}") + "plugin 'alchemy' of pass 'ao' runs no base technique; remove ao.base");
}

TEST_F(ConfigTest, TheWrapperMustWireWhatItsBaseReads) {
  const std::string yaml = with(kWrapped, "inputs: {depth: gbuffer.depth, normal: gbuffer.normal}", "inputs: {depth: gbuffer.depth}");
  EXPECT_EQ(error(yaml), at(yaml, "name: mssao") +
                             "base plugin 'alchemy' of pass 'mssao' reads input 'normal' (rgba16f), which mssao.inputs must wire");
}

TEST_F(ConfigTest, TheWrapperMustWireWhatItsBasesParametersMakeItRead) {
  const std::string yaml = with(with(kWrapped, "inputs: {depth: gbuffer.depth, normal: gbuffer.normal}", "inputs: {depth: gbuffer.depth}"),
                                "base: {plugin: alchemy, params: {radius: 2, samples: 4}}",
                                "base: {plugin: chosen_normal, params: {radius: 2}}");
  EXPECT_EQ(error(yaml), at(yaml, "name: mssao") +
                             "base plugin 'chosen_normal' of pass 'mssao' reads input 'normal' (rgba16f), required by "
                             "mssao.base.normal = gbuffer, which mssao.inputs must wire");
  EXPECT_EQ(load(yaml, {"mssao.base.normal=depth"}).passes[1].inputs.size(), 1u);
}

TEST_F(ConfigTest, UnknownBasePlugin) {
  const std::string yaml = with(kWrapped, "base: {plugin: alchemy", "base: {plugin: alcemy");
  EXPECT_EQ(error(yaml), at(yaml, "alcemy") + "unknown plugin 'alcemy' in mssao.base.plugin (did you mean 'alchemy'?)");
}

TEST_F(ConfigTest, BaseNeedsAPlugin) {
  const std::string yaml = with(kWrapped, "base: {plugin: alchemy, params:", "base: {params:");
  EXPECT_EQ(error(yaml), at(yaml, "{params") + "missing required key 'mssao.base.plugin'");
}

TEST_F(ConfigTest, UnknownBaseKey) {
  const std::string yaml = with(kWrapped, "base: {plugin: alchemy, params:", "base: {plugin: alchemy, parameters:");
  EXPECT_EQ(error(yaml), at(yaml, "parameters") + "unknown key 'mssao.base.parameters'");
}

TEST_F(ConfigTest, BaseParametersAreValidatedAgainstTheBasePlugin) {
  const std::string out_of_range = with(kWrapped, "radius: 2", "radius: 500");
  EXPECT_EQ(error(out_of_range), at(out_of_range, "500") + "mssao.base.radius = 500 is out of range [0.01, 100] m");
  const std::string unknown = with(kWrapped, "radius: 2", "levels: 2");
  EXPECT_EQ(error(unknown), at(unknown, "levels: 2") + "unknown parameter 'mssao.base.levels' of plugin 'alchemy'");
}

// inputs

TEST_F(ConfigTest, UnknownInputSlotSuggestsTheClosest) {
  const std::string yaml = with(kValid, "{depth: gbuffer.depth, normal", "{dpth: gbuffer.depth, normal");
  EXPECT_EQ(error(yaml),
            file() + ":9:14: error: unknown input 'ao.inputs.dpth' of plugin 'alchemy' (did you mean 'depth'?)");
}

TEST_F(ConfigTest, InputMustNameAPassOutput) {
  for (const char* source : {"gbuffer", "gbuffer.", ".depth", "gbuffer.depth.x"}) {
    const std::string yaml =
        with(kValid, "{depth: gbuffer.depth, normal", std::string("{depth: '") + source + "', normal");
    EXPECT_EQ(error(yaml), at(yaml, "'" + std::string(source)) +
                               "ao.inputs.depth must name an output as 'pass.output', got '" + source + "'");
  }
}

TEST_F(ConfigTest, UnknownProducerPassSuggestsTheClosest) {
  const std::string yaml = with(kValid, "{depth: gbuffer.depth, normal", "{depth: gbufer.depth, normal");
  EXPECT_EQ(error(yaml), file() + ":9:21: error: unknown pass 'gbufer' in ao.inputs.depth (did you mean 'gbuffer'?)");
}

TEST_F(ConfigTest, UnknownProducerOutputSuggestsTheClosest) {
  const std::string yaml = with(kValid, "{depth: gbuffer.depth, normal", "{depth: gbuffer.dpth, normal");
  EXPECT_EQ(
      error(yaml),
      at(yaml, "gbuffer.dpth") +
          "unknown output 'dpth' of pass 'gbuffer' (plugin 'gbuffer') in ao.inputs.depth (did you mean 'depth'?)");
}

TEST_F(ConfigTest, InputFormatMustMatch) {
  const std::string yaml = with(kValid, "{ao: ao.ao, depth", "{ao: gbuffer.albedo, depth");
  EXPECT_EQ(error(yaml),
            at(yaml, "gbuffer.albedo") + "'gbuffer.albedo' is rgba8 but input 'ao' of plugin 'blur' expects r16f");
}

TEST_F(ConfigTest, InputScaleMustMatch) {
  const std::string yaml =
      with(with(kValid, "  - name: ao\n",
                "  - {name: half, plugin: half_depth, inputs: {depth: gbuffer.depth}}\n  - name: ao\n"),
           "{depth: gbuffer.depth, normal", "{depth: half.depth, normal");
  EXPECT_EQ(error(yaml), at(yaml, "half.depth") +
                             "'half.depth' has scale 0.5 but input 'depth' of plugin 'alchemy' expects scale 1");
}

TEST_F(ConfigTest, MissingRequiredInput) {
  const std::string yaml = with(kValid, "{ao: blur.ao, color: gbuffer.color}", "{ao: blur.ao}");
  EXPECT_EQ(error(yaml),
            file() + ":11:5: error: missing required input 'blend.inputs.color' (rgba8) of plugin 'blend'");
}

TEST_F(ConfigTest, AParametersValueMakesAnOptionalInputRequired) {
  const std::string yaml = with(kValid, "{ao: ao.ao, depth: gbuffer.depth}", "{ao: ao.ao}");
  EXPECT_EQ(error(yaml), at(yaml, "{name: blur") + "missing required input 'blur.inputs.depth' (r32f) of plugin "
                                                   "'blur', required by blur.mode = bilateral");
}

TEST_F(ConfigTest, PassWithoutInputsMissesItsRequiredOnes) {
  const std::string yaml = with(kValid, "    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}\n", "");
  EXPECT_EQ(error(yaml), file() + ":6:5: error: missing required input 'ao.inputs.depth' (r32f) of plugin 'alchemy'");
}

TEST_F(ConfigTest, PassCannotReadItself) {
  const std::string yaml = with(kValid, "{ao: ao.ao, depth", "{ao: blur.ao, depth");
  EXPECT_EQ(error(yaml), at(yaml, "blur.ao") + "pass 'blur' cannot read its own output 'blur.ao'");
}

TEST_F(ConfigTest, CycleIsNamedInTheDirectionDataFlows) {
  const std::string yaml = kHeader + R"(passes:
  - {name: gbuffer, plugin: gbuffer}
  - {name: first, plugin: blur, inputs: {ao: third.ao}}
  - {name: second, plugin: blur, inputs: {ao: first.ao}}
  - {name: third, plugin: blur, inputs: {ao: second.ao}}
  - {name: blend, plugin: blend, inputs: {ao: third.ao, color: gbuffer.color}}
)";
  EXPECT_EQ(error(yaml), at(yaml, "third.ao") +
                             "input cycle: first -> second -> third -> first (each pass's output feeds the next)");
}

TEST_F(ConfigTest, TwoPassCycle) {
  const std::string cycle = kHeader + R"(passes:
  - {name: a, plugin: blur, inputs: {ao: b.ao}}
  - {name: b, plugin: blur, inputs: {ao: a.ao}}
)";
  EXPECT_EQ(error(cycle), at(cycle, "b.ao") + "input cycle: a -> b -> a (each pass's output feeds the next)");
}

// --set errors carry the override as their location

TEST_F(ConfigTest, OverrideWithoutEquals) {
  EXPECT_EQ(error(kValid, {"ao.radius"}), "--set ao.radius: error: override 'ao.radius' must have the form KEY=VALUE");
}

TEST_F(ConfigTest, OverrideKeyWithEmptyName) {
  EXPECT_EQ(error(kValid, {"ao..radius=2"}),
            "--set ao..radius=2: error: override key 'ao..radius' must be names separated by single dots");
  EXPECT_EQ(error(kValid, {"=2"}), "--set =2: error: override key '' must be names separated by single dots");
}

TEST_F(ConfigTest, OverrideValueMustBeYaml) {
  EXPECT_EQ(error(kValid, {"camera.eye=[0,2"}),
            "--set camera.eye=[0,2: error: override value for 'camera.eye' is not valid YAML: end of sequence flow not "
            "found");
}

TEST_F(ConfigTest, OverrideOfUnknownPassSuggestsTheClosest) {
  EXPECT_EQ(error(kValid, {"a0.radius=2"}),
            "--set a0.radius=2: error: unknown pass 'a0' in override key 'a0.radius' (did you mean 'ao'?)");
  EXPECT_EQ(
      error(kValid, {"camra.eye=[0,2,5]"}),
      "--set camra.eye=[0,2,5]: error: unknown pass 'camra' in override key 'camra.eye' (did you mean 'camera'?)");
}

TEST_F(ConfigTest, OverrideOfUnknownKeySuggestsTheClosest) {
  EXPECT_EQ(error(kValid, {"output.widht=640"}),
            "--set output.widht=640: error: unknown key 'output.widht' (did you mean 'width'?)");
}

TEST_F(ConfigTest, OverrideOfUnknownParameterSuggestsTheClosest) {
  EXPECT_EQ(error(kValid, {"ao.radus=2"}),
            "--set ao.radus=2: error: unknown parameter 'ao.radus' of plugin 'alchemy' (did you mean 'radius'?)");
}

TEST_F(ConfigTest, OverrideValueOutOfRange) {
  EXPECT_EQ(error(kValid, {"ao.radius=500"}),
            "--set ao.radius=500: error: ao.radius = 500 is out of range [0.01, 100] m");
}

TEST_F(ConfigTest, OverrideValueOfWrongType) {
  EXPECT_EQ(error(kValid, {"camera.eye=[0,2]"}),
            "--set camera.eye=[0,2]: error: camera.eye must be a list of 3 numbers, got a list of 2");
  EXPECT_EQ(error(kValid, {"camera.eye=[0,x,5]"}),
            "--set camera.eye=[0,x,5]: error: camera.eye[1] must be a number, got 'x'");
  EXPECT_EQ(error(kValid, {"output.width=wide"}),
            "--set output.width=wide: error: output.width must be an integer, got 'wide'");
}

TEST_F(ConfigTest, OverrideOfScene) {
  EXPECT_EQ(error(kValid, {"scene=sponz"}),
            "--set scene=sponz: error: unknown scene 'sponz' (did you mean 'sponza'?); the scenes are default, sponza, "
            "cornell_box");
}

TEST_F(ConfigTest, OverrideOfAPassNeedsAField) {
  EXPECT_EQ(
      error(kValid, {"ao=2"}),
      "--set ao=2: error: override key 'ao' names a pass; set one of its fields, such as 'ao.plugin' or 'ao.<param>'");
}

TEST_F(ConfigTest, OverrideCannotGoInsideAValue) {
  EXPECT_EQ(error(kValid, {"ao.radius.x=1"}),
            "--set ao.radius.x=1: error: cannot set 'ao.radius.x': 'radius' is not a map");
}

TEST_F(ConfigTest, OverriddenPluginMustExist) {
  EXPECT_EQ(error(kValid, {"ao.plugin=alchemi"}),
            "--set ao.plugin=alchemi: error: unknown plugin 'alchemi' in ao.plugin (did you mean 'alchemy'?)");
}

TEST_F(ConfigTest, OverriddenPluginValidatesTheParameters) {
  EXPECT_EQ(error(kValid, {"ao.plugin=crytek", "ao.radius=50"}),
            "--set ao.radius=50: error: ao.radius = 50 is out of range [0.01, 10] m");
  // The file's parameters stay where the file put them.
  EXPECT_EQ(error(kValid, {"ao.plugin=blend"}),
            at(kValid, "radius") + "unknown parameter 'ao.radius' of plugin 'blend'");
}

TEST_F(ConfigTest, OverriddenInputIsWiredLikeTheFile) {
  EXPECT_EQ(error(kValid, {"blur.inputs.ao=gbuffer.albedo"}),
            "--set blur.inputs.ao=gbuffer.albedo: error: 'gbuffer.albedo' is rgba8 but input 'ao' of plugin 'blur' "
            "expects r16f");
  EXPECT_EQ(error(kValid, {"blur.inputs.a0=ao.ao"}),
            "--set blur.inputs.a0=ao.ao: error: unknown input 'blur.inputs.a0' of plugin 'blur' (did you mean 'ao'?)");
}

TEST_F(ConfigTest, OverriddenBaseIsValidated) {
  EXPECT_EQ(error(kWrapped, {"mssao.base.plugin=blend"}),
            "--set mssao.base.plugin=blend: error: plugin 'blend' in mssao.base.plugin is not a base technique, so it "
            "cannot run inside another pass");
  EXPECT_EQ(error(kWrapped, {"mssao.base.radius=0"}),
            "--set mssao.base.radius=0: error: mssao.base.radius = 0 is out of range [0.01, 100] m");
}

TEST_F(ConfigTest, ValueInsideAnOverriddenMapIsLocatedAtTheOverride) {
  EXPECT_EQ(error(kValid, {"output={width: 0, height: 20}"}),
            "--set output={width: 0, height: 20}: error: output.width = 0 is out of range [1, 16384]");
  EXPECT_EQ(error(kValid, {"output={width: 10, height: 20}", "output.height=0"}),
            "--set output.height=0: error: output.height = 0 is out of range [1, 16384]");
}

TEST_F(ConfigTest, FileErrorsComeBeforeOverridesApply) {
  EXPECT_EQ(error("", {"scene=default"}), file() + ": error: the config must be a map, got nothing");
}

// Suggestions

TEST(DidYouMean, SuggestsWithinTwoEdits) {
  const std::array<std::string_view, 3> names{"radius", "samples", "mode"};
  EXPECT_EQ(closest_name("radus", names), "radius");
  EXPECT_EQ(closest_name("sampels", names), "samples");
  EXPECT_EQ(closest_name("mod", names), "mode");
  EXPECT_EQ(did_you_mean("radiuss", names), " (did you mean 'radius'?)");
}

TEST(DidYouMean, ShortWordsGetFewerEdits) {
  const std::array<std::string_view, 2> names{"ao", "blur"};
  EXPECT_EQ(closest_name("a0", names), "ao");
  EXPECT_EQ(closest_name("xy", names), std::nullopt);
  EXPECT_EQ(closest_name("x", names), std::nullopt);
}

TEST(DidYouMean, SuggestsTheOnlyNameAWordAbbreviates) {
  const std::array<std::string_view, 3> names{"fov_y_deg", "far", "near"};
  EXPECT_EQ(closest_name("fov", names), "fov_y_deg");
  const std::array<std::string_view, 2> ambiguous{"bilateral", "bilinear"};
  EXPECT_EQ(closest_name("bil", ambiguous), std::nullopt);
}

TEST(DidYouMean, SaysNothingWhenNothingIsClose) {
  const std::array<std::string_view, 2> names{"gbuffer", "blend"};
  EXPECT_EQ(did_you_mean("lighting", names), "");
  EXPECT_EQ(did_you_mean("x", {}), "");
}

}  // namespace
}  // namespace aolab
