// The renderer: culling and allocation, blur, blend, and running plugins as children.
#include "test_pipelines.hpp"
#include "test_support.hpp"

#include "gl/readback.hpp"
#include "pipeline/pass_timings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace aolab::test {
namespace {


std::vector<std::string> output_names(PipelineRun& run) {
  std::vector<std::string> names;
  for (const Renderer::Output& output : run.renderer().outputs()) names.push_back(output.pass + "." + output.slot);
  return names;
}

std::vector<std::string> pass_names(PipelineRun& run) {
  std::vector<std::string> names;
  for (const PassTimings& pass : run.renderer().timings().passes) names.push_back(pass.name);
  return names;
}

// Mean squared difference between each pixel and the mean of its 3x3 neighbourhood: the
// high-frequency energy a blur must remove.
double local_variance(const Image& image) {
  double sum = 0;
  int count = 0;
  for (int y = 1; y + 1 < image.height; ++y)
    for (int x = 1; x + 1 < image.width; ++x) {
      double neighbourhood = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) neighbourhood += image.at(x + dx, y + dy);
      const double delta = image.at(x, y) - neighbourhood / 9.0;
      sum += delta * delta;
      ++count;
    }
  return sum / count;
}

// The bilateral blur by its definition, on the CPU in floats: horizontal, then vertical, taps
// clamped to the image.
Image bilateral_blur(const Image& ao, const Image& depth, int radius, float sigma, float tolerance) {
  auto filter = [&](const Image& values, glm::ivec2 direction) {
    Image result = values;
    for (int y = 0; y < values.height; ++y)
      for (int x = 0; x < values.width; ++x) {
        const float center = depth.at(x, y);
        double sum = 0, weight_sum = 0;
        for (int i = -radius; i <= radius; ++i) {
          const int tx = std::clamp(x + i * direction.x, 0, values.width - 1);
          const int ty = std::clamp(y + i * direction.y, 0, values.height - 1);
          const float relative = (depth.at(tx, ty) - center) / (tolerance * center);
          const double weight = std::exp(-i * i / (2.0 * sigma * sigma)) * std::max(0.0f, 1.0f - relative * relative);
          sum += weight * values.at(tx, ty);
          weight_sum += weight;
        }
        result.at(x, y) = static_cast<float>(sum / weight_sum);
      }
    return result;
  };
  return filter(filter(ao, {1, 0}), {0, 1});
}

// llvmpipe's first GL_TIME_ELAPSED of a context can read the machine's uptime (786,820 ms seen).
TEST(PassTimings, AGlTimeLongerThanTheWallClockAroundThePassIsDropped) {
  EXPECT_EQ(plausible_gl_ms(786'820'000'000ull, 4.0), std::nullopt);
  EXPECT_EQ(plausible_gl_ms(20'000'000ull, 4.0), std::nullopt);
  EXPECT_EQ(plausible_gl_ms(3'500'000ull, 4.0), 3.5);
  EXPECT_EQ(plausible_gl_ms(0, 4.0), 0.0);
}

TEST(Pipeline, DepthOnlyTechniqueAllocatesNoNormalTarget) {
  auto run = make_run(kDefaultSceneGBuffer +
                      "  - {name: ao, plugin: depth_only, inputs: {depth: gbuffer.depth}}\n"
                      "  - {name: blend, plugin: blend, params: {mode: ao_only}, inputs: {ao: ao.ao}}\n");
  run->render(1);
  EXPECT_EQ(output_names(*run), (std::vector<std::string>{"gbuffer.depth", "ao.ao", "blend.color"}));
  const std::size_t pixels = 80 * 48;
  // depth r32f + the rasterizer's depth buffer (4 + 4), ao r16f (2), final rgba16f (8)
  EXPECT_EQ(run->renderer().target_bytes(), pixels * (4 + 4 + 2 + 8));
  const Image depth = run->read("gbuffer", "depth");
  const Image ao = run->read("ao", "ao");
  EXPECT_NEAR(ao.at(40, 10), std::exp(-depth.at(40, 10) / 10.0f), 1e-3f);
}

TEST(Pipeline, PassesNobodyReadsAreNotRun) {
  auto run = make_run(kDefaultSceneGBuffer + kAlchemyPass +
                      "  - {name: unused, plugin: blur, inputs: {ao: ao.ao}}\n"
                      "  - {name: blend, plugin: blend, inputs: {ao: ao.ao, color: gbuffer.color}}\n");
  run->render(1);
  EXPECT_EQ(pass_names(*run), (std::vector<std::string>{"gbuffer", "ao", "blend"}));
  const std::vector<std::string> outputs = output_names(*run);
  EXPECT_EQ(std::count(outputs.begin(), outputs.end(), "gbuffer.albedo"), 0);
  EXPECT_EQ(std::count(outputs.begin(), outputs.end(), "unused.ao"), 0);
}

TEST(Pipeline, BlurKeepsTheMeanAndRemovesNoise) {
  auto run = make_run(kDefaultSceneGBuffer + kAlchemyPass + "  - {name: blur, plugin: blur, inputs: {ao: ao.ao}}\n",
                      {"ao.samples=3"});
  run->render(1);
  const Image noisy = run->read("ao", "ao");
  const Image blurred = run->read("blur", "ao");
  EXPECT_NEAR(channel_stats(blurred).mean, channel_stats(noisy).mean, 0.01);
  EXPECT_LT(channel_stats(blurred).variance, channel_stats(noisy).variance);
  EXPECT_LT(local_variance(blurred), 0.2 * local_variance(noisy));
}

// The plugin's horizontal pass writes groups of four pixels, so widths that are not a multiple of
// four leave the last group partial (81: one pixel; 86: two, in a target of even width), and odd
// heights leave the last row without a 2x2 quad partner inside the image.
void expect_blur_is_its_definition(const std::string& mode, int width, float tolerance) {
  SCOPED_TRACE(mode + " at width " + std::to_string(width));
  auto run = make_run(kDefaultSceneGBuffer + kAlchemyPass +
                          "  - {name: blur, plugin: blur, params: {mode: " + mode +
                          "}, inputs: {ao: ao.ao, depth: gbuffer.depth}}\n",
                      {"output.width=" + std::to_string(width), "output.height=47", "ao.samples=3"});
  run->render(1);
  const Image noisy = run->read("ao", "ao");
  const Image expected = bilateral_blur(noisy, run->read("gbuffer", "depth"), 4, 2.0f, tolerance);
  const Image blurred = run->read("blur", "ao");
  double error_sum = 0;
  float worst = 0, change = 0;
  for (std::size_t i = 0; i < blurred.pixels.size(); ++i) {
    error_sum += std::abs(blurred.pixels[i] - expected.pixels[i]);
    worst = std::max(worst, std::abs(blurred.pixels[i] - expected.pixels[i]));
    change = std::max(change, std::abs(blurred.pixels[i] - noisy.pixels[i]));
  }
  // The plugin keeps the intermediate depth in half floats: a depth one half-float step off moves
  // a weight near the tolerance by about 2 %.
  EXPECT_LT(error_sum / blurred.pixels.size(), 5e-4);
  EXPECT_LT(worst, 1e-2f);
  EXPECT_GT(change, 0.05f);  // the comparison saw real filtering
}

TEST(Pipeline, BilateralBlurIsItsDefinitionAtWidthsNotAMultipleOfFour) {
  expect_blur_is_its_definition("bilateral", 81, 0.05f);
  expect_blur_is_its_definition("bilateral", 86, 0.05f);
}

TEST(Pipeline, GaussianBlurIsItsDefinition) {
  // An infinite depth tolerance gives every tap its Gaussian weight.
  expect_blur_is_its_definition("gaussian", 81, std::numeric_limits<float>::infinity());
}

TEST(Pipeline, BilateralBlurNeedsDepth) {
  const std::string blur = kDefaultSceneGBuffer + kAlchemyPass + "  - {name: blur, plugin: blur, inputs: {ao: ao.ao}}\n";
  EXPECT_EQ(load_error(blur, {"blur.mode=bilateral"}),
            "missing required input 'blur.inputs.depth' (r32f) of plugin 'blur', required by blur.mode = bilateral");
  EXPECT_NO_THROW(make_run(blur, {"blur.mode=gaussian"}));
}

TEST(Pipeline, AParameterEditThatNeedsAnUnwiredInputIsRefused) {
  auto run = make_run(kDefaultSceneGBuffer + kAlchemyPass + "  - {name: blur, plugin: blur, inputs: {ao: ao.ao}}\n");
  ParamValues bilateral = run->config().passes[2].params;
  bilateral.values[bilateral.index_of("mode")] = {1};
  EXPECT_THROW(run->set_params("blur", bilateral), ConfigError);
  EXPECT_EQ(run->config().passes[2].params.choice("mode"), "gaussian");
  EXPECT_NO_THROW(run->render(1));
}

TEST(Pipeline, MultiplyBlendNeedsTheColour) {
  const std::string blend = kDefaultSceneGBuffer + kAlchemyPass + "  - {name: blend, plugin: blend, inputs: {ao: ao.ao}}\n";
  EXPECT_EQ(load_error(blend),
            "missing required input 'blend.inputs.color' (rgba8) of plugin 'blend', required by blend.mode = multiply");
  EXPECT_NO_THROW(make_run(blend, {"blend.mode=ao_only"}));
}

TEST(Pipeline, BlendIsColourTimesAo) {
  auto run = make_run(kDefaultSceneGBuffer + kAlchemyPass +
                      "  - {name: blend, plugin: blend, inputs: {ao: ao.ao, color: gbuffer.color}}\n");
  run->render(1);
  const Image color = run->read("gbuffer", "color");
  const Image ao = run->read("ao", "ao");
  const Image final_image = run->read("blend", "color");
  float worst = 0;
  for (int y = 0; y < color.height; ++y)
    for (int x = 0; x < color.width; ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(final_image.at(x, y, c) - color.at(x, y, c) * ao.at(x, y)));
  EXPECT_LT(worst, 1e-3f);
  EXPECT_LT(channel_stats(ao).min, 0.8f);  // the comparison saw real occlusion
}

TEST(Pipeline, AoOnlyBlendShowsTheAo) {
  auto run = make_run(kDefaultSceneGBuffer + kAlchemyPass +
                      "  - {name: blend, plugin: blend, params: {mode: ao_only}, inputs: {ao: ao.ao}}\n");
  run->render(1);
  const Image ao = run->read("ao", "ao");
  const Image final_image = run->read("blend", "color");
  for (int y = 0; y < ao.height; y += 7)
    for (int x = 0; x < ao.width; x += 5) ASSERT_NEAR(final_image.at(x, y, 1), ao.at(x, y), 1e-3f);
}

TEST(Pipeline, ChildPassRunsAPluginAtAnySize) {
  // A half-size G-buffer and Alchemy run as children must equal the same pipeline run at half size.
  auto full = make_run(kDefaultSceneGBuffer + kAlchemyPass);
  auto half = make_run(kDefaultSceneGBuffer + kAlchemyPass, {"output.width=40", "output.height=24"});
  half->render(1);

  Host& host = full->renderer();
  const Camera& camera = full->renderer().camera();
  auto gbuffer = host.create_child("gbuffer", ParamValues::defaults(*plugins().find("gbuffer")));
  auto alchemy = host.create_child("alchemy", ParamValues::defaults(*plugins().find("alchemy")));
  const Texture depth = host.acquire(Format::R32F, 40, 24);
  const Texture normal = host.acquire(Format::RGBA16F, 40, 24);
  const Texture ao = host.acquire(Format::R16F, 40, 24);
  const std::vector<NamedTexture> geometry{{"depth", depth}, {"normal", normal}};
  gbuffer->execute(camera, {}, geometry);
  alchemy->execute(camera, geometry, std::vector<NamedTexture>{{"ao", ao}});

  const Image expected = half->read("ao", "ao");
  const Image actual = read_texture(ao);
  ASSERT_EQ(actual.width, 40);
  EXPECT_EQ(actual.pixels, expected.pixels);
  EXPECT_LT(channel_stats(actual).min, 0.8f);
}

TEST(Pipeline, TimingsHaveOneSamplePerMeasuredFrame) {
  auto run = make_run(kDefaultSceneGBuffer + kAlchemyPass);
  run->render(3, 2);
  const FrameTimings& timings = run->renderer().timings();
  ASSERT_EQ(timings.frame_ms.size(), 3u);
  double passes = 0;
  for (const PassTimings& pass : timings.passes) {
    ASSERT_EQ(pass.wall_ms.size(), 3u);
    EXPECT_GT(pass.wall_ms.front(), 0.0);
    passes += pass.wall_ms.front();
  }
  EXPECT_LE(passes, timings.frame_ms.front());
  EXPECT_GE(timings.host_overhead_ms(), 0.0);
}

// Medians do not add: the frame median minus the pass medians would be 10 - (2 + 9) = -1 here.
TEST(Pipeline, HostOverheadIsTheMedianOfEachFramesTimeOutsideThePasses) {
  FrameTimings timings;
  timings.frame_ms = {10.0, 12.0, 9.5};
  timings.passes.push_back({"gbuffer", "gbuffer", {2.0, 9.0, 1.0}, {}, {}});
  timings.passes.push_back({"ao", "alchemy", {7.5, 2.0, 8.0}, {}, {}});
  EXPECT_DOUBLE_EQ(timings.host_overhead_ms(), 0.5);
}

// A uniform declared with another type than the host sets (int u_near, a float) fails in the draw.
TEST(Pipeline, AGlErrorInAPassIsReportedOnceNamingIt) {
  plugins();  // sets the test process's AOLAB_SHADER_PATH
  const std::string saved = std::getenv("AOLAB_SHADER_PATH");
  const std::filesystem::path shaders = temp_dir();
  write_file(shaders / "depth_only/depth_only.frag",
             "#version 450 core\nuniform sampler2D u_depth;\nuniform int u_near;\nlayout(location = 0) out float o_ao;\n"
             "void main() { o_ao = u_near > 100 ? 0.5 : 1.0; }\n");
  setenv("AOLAB_SHADER_PATH", (shaders.string() + ":" + saved).c_str(), 1);
  auto run = make_run(kDefaultSceneGBuffer + "  - {name: ao, plugin: depth_only, inputs: {depth: gbuffer.depth}}\n");
  setenv("AOLAB_SHADER_PATH", saved.c_str(), 1);
  const ExpectedGlErrors gl_errors;
  testing::internal::CaptureStderr();
  run->render(3);
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(gl_errors.seen(), 3) << "the driver reports the error in every frame";
  const std::string expected = "GL error GL_INVALID_OPERATION in pass 'ao' (plugin depth_only); reported once";
  EXPECT_NE(log.find(expected), std::string::npos) << log;
  EXPECT_EQ(log.find(expected), log.rfind(expected)) << "once, not once per frame: " << log;
  EXPECT_EQ(log.find("pass 'gbuffer'"), std::string::npos) << log;
}

}  // namespace
}  // namespace aolab::test
