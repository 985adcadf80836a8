// A pass at `scale: 0.5` or 0.25: the joint bilateral upsample against its definition at a depth
// edge, the option's validation, and every AO technique, MSSAO and temporal running at half
// resolution close to what they compute at full resolution.
#include "test_support.hpp"

#include "gl/readback.hpp"
#include "pipeline/config_writer.hpp"
#include "pipeline/pipeline_config.hpp"
#include "pipeline/reduced_geometry.hpp"
#include "pipeline/renderer.hpp"
#include "scene/builtin_scenes.hpp"

#include <glad/gl.h>
#include <gtest/gtest.h>

#include <cmath>

namespace aolab::test {
namespace {

// An 8x4 frame of depth 1 m on the left half and 10 m on the right, reduced to 4x2.
constexpr int kWidth = 8, kHeight = 4;

Texture upload(Host& host, Format format, int width, int height, const std::vector<float>& values) {
  const Texture texture = host.acquire(format, width, height);
  glTextureSubImage2D(texture.id, 0, 0, 0, width, height, GL_RED, GL_FLOAT, values.data());
  return texture;
}

float reduced_value(int x, int y) { return 0.1f + 0.1f * x + 0.05f * y; }

// A 4x2 image upsampled to the 8x4 frame, with the reduced geometry downsampled from the frame's:
// depths 1, 1, 10, 10 in the lower reduced row and 1, 1, 10, 4 in the upper one. With `normals`,
// every surface faces the camera, so the normals change no weight and the result is the depth-only
// one, read from the packed keys.
Image upsampled_at_depth_edge(bool normals) {
  auto run = make_run("output: {width: 8, height: 4}\nscene: plane\n"
                      "camera: {eye: [0, 2, 4], target: [0, 0, 0], fov_y_deg: 50}\n"
                      "passes:\n  - {name: gbuffer, plugin: gbuffer}\n");
  Host& host = run->renderer();
  std::vector<float> full_depth(kWidth * kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) full_depth[y * kWidth + x] = x < kWidth / 2 ? 1.0f : 10.0f;
  full_depth[3 * kWidth + 6] = 3.0f;  // a pixel like no reduced texel around it: a thin feature
  full_depth[3 * kWidth + 7] = 4.0f;  // the texel reduced texel (3, 1) keeps
  Texture full_normal;
  if (normals) {
    full_normal = host.acquire(Format::RGBA16F, kWidth, kHeight);
    const float facing_camera[4] = {0, 0, 1, 0};
    glClearTexImage(full_normal.id, 0, GL_RGBA, GL_FLOAT, facing_camera);
  }
  ReducedGeometry geometry(host, 0.5f, upload(host, Format::R32F, kWidth, kHeight, full_depth), full_normal);
  const ParamValues params = ParamValues::defaults(*plugins().find("blend"));
  const Frame frame{&run->renderer().camera(), &params, kWidth, kHeight, {}, {}};
  geometry.downsample(frame);
  std::vector<float> image(8);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) image[y * 4 + x] = reduced_value(x, y);
  const Texture reduced = upload(host, Format::R32F, 4, 2, image);
  const Texture full = host.acquire(Format::R32F, kWidth, kHeight);
  geometry.upsample(frame, reduced, full);
  return read_texture(full);
}

TEST(ReducedResolution, UpsampleWeighsOnlyTexelsOfItsOwnSurface) {
  for (bool normals : {false, true}) {
    SCOPED_TRACE(normals ? "depth and normals" : "depth");
    const Image result = upsampled_at_depth_edge(normals);
    // Pixel (3, 1) sits a quarter texel left of reduced column 2 (x 1.25, y 0.25): bilinear weights
    // 0.75/0.25 across, 0.75/0.25 up; column 2 lies 9 m behind, beyond the 10 % tolerance, so only
    // column 1 counts: 0.75 v(1,0) + 0.25 v(1,1). A plain bilinear upsample would mix in column 2.
    EXPECT_NEAR(result.at(3, 1), 0.75f * reduced_value(1, 0) + 0.25f * reduced_value(1, 1), 1e-6f);
    // Pixel (4, 1), across the edge, the other way round: only column 2.
    EXPECT_NEAR(result.at(4, 1), 0.75f * reduced_value(2, 0) + 0.25f * reduced_value(2, 1), 1e-6f);
    // Pixel (1, 2) on the near plane: every neighbour alike, plain bilinear (x 0.25, y 0.75).
    const float bilinear = 0.75f * (0.25f * reduced_value(0, 0) + 0.75f * reduced_value(0, 1)) +
                           0.25f * (0.25f * reduced_value(1, 0) + 0.75f * reduced_value(1, 1));
    EXPECT_NEAR(result.at(1, 2), bilinear, 1e-6f);
    // Pixel (6, 3) at 3 m: no texel within tolerance, so the nearest in depth, texel (3, 1) at 4 m.
    EXPECT_NEAR(result.at(6, 3), reduced_value(3, 1), 1e-6f);
  }
}

const std::string kBoxView = "{eye: [0, 2.5, 4], target: [0, 0.3, 0], fov_y_deg: 50}";

// An AO pass of `plugin` (and `settings`) reading the G-buffer's depth, and its normal if it has that input.
std::string technique(const std::string& plugin, const std::string& settings = "") {
  const PluginDescriptor& descriptor = *plugins().find(plugin);
  bool reads_normals = false;
  for (std::uint32_t i = 0; i < descriptor.input_count; ++i)
    reads_normals |= std::string_view(descriptor.inputs[i].name) == "normal";
  return "plugin: " + plugin + settings + ", inputs: {depth: gbuffer.depth" +
         (reads_normals ? ", normal: gbuffer.normal}" : "}");
}

// `ao_pass` on the box scene with a depth-aware blur, at `scale` (the AO pass and the blur).
std::string scaled_pipeline(const std::string& ao_pass, const std::string& scale,
                            const std::string& extra_pass = "", const std::string& blur_input = "ao.ao") {
  return "output: {width: 96, height: 64}\nscene: box\ncamera: " + kBoxView +
         "\npasses:\n  - {name: gbuffer, plugin: gbuffer}\n  - {name: ao, scale: " + scale + ", " + ao_pass + "}\n" +
         extra_pass +
         "  - {name: blur, plugin: blur, scale: " + scale + ", inputs: {ao: " + blur_input +
         ", depth: gbuffer.depth}}\n";
}

std::string config_error(const std::string& yaml) {
  try {
    load_pipeline(write_file(temp_dir() / "pipeline.yaml", yaml), {}, plugins(), builtin_scene_names());
  } catch (const ConfigError& error) {
    return error.what();
  }
  ADD_FAILURE() << "the pipeline loaded";
  return "";
}

TEST(ReducedResolution, RefusesUnsupportedScalesAndPassesThatCannotTakeOne) {
  EXPECT_TRUE(contains(config_error(scaled_pipeline(technique("gtao"), "0.3")),
                       "pipeline.yaml:6:23: error: ao.scale = 0.3 is not a supported scale: use 1, 0.5 or 0.25"));
  const std::string head = "output: {width: 96, height: 64}\nscene: box\ncamera: " + kBoxView + "\npasses:\n";
  EXPECT_TRUE(contains(config_error(head + "  - {name: gbuffer, plugin: gbuffer, scale: 0.5}\n"),
                       "pipeline.yaml:5:45: error: pass 'gbuffer' cannot run at scale 0.5: it reads no "
                       "full-resolution depth to downsample"));
  const std::string half_sao = "  - {name: gbuffer, plugin: gbuffer}\n"
                               "  - {name: ao, plugin: sao, scale: 0.5, inputs: {depth: gbuffer.depth}}\n";
  EXPECT_TRUE(contains(
      config_error(head + half_sao + "  - {name: blend, plugin: blend, scale: 0.5, inputs: {ao: ao.ao, color: gbuffer.color}}\n"),
      "pipeline.yaml:7:41: error: pass 'blend' cannot run at scale 0.5: it reads no full-resolution depth to downsample"));
  EXPECT_TRUE(contains(
      config_error(head + "  - {name: gbuffer, plugin: gbuffer}\n"
                          "  - {name: ao, plugin: sao, inputs: {depth: gbuffer.depth}}\n"
                          "  - {name: accumulated, plugin: temporal, scale: 0.5, inputs: {ao: ao.ao, depth: gbuffer.depth}}\n"),
      "pipeline.yaml:7:50: error: pass 'accumulated' cannot run at scale 0.5: its input 'ao' comes from 'ao.ao' at "
      "scale 1, and only depth and normal are downsampled"));
  EXPECT_TRUE(contains(
      config_error(head + half_sao + "  - {name: blur, plugin: blur, scale: 0.25, inputs: {ao: ao.ao, depth: gbuffer.depth}}\n"),
      "pipeline.yaml:7:39: error: pass 'blur' cannot run at scale 0.25: its input 'ao' comes from 'ao.ao' at scale "
      "0.5, and a scaled pass reads scaled images only at its own scale"));
}

// Mean visibility over the frame of blur.ao, the AO a blend would use.
double mean_ao(const std::string& yaml, int frames = 1) {
  auto run = make_run(yaml);
  run->render(frames);
  const Image ao = run->read("blur", "ao");
  EXPECT_EQ(ao.width, 96);
  return channel_stats(ao).mean;
}

TEST(ReducedResolution, EveryTechniqueAtHalfResolutionKeepsItsMean) {
  for (const char* plugin : {"alchemy", "sao", "ue4", "gtao", "hbao", "ssao", "vbao"}) {
    const double full = mean_ao(scaled_pipeline(technique(plugin), "1"));
    EXPECT_NEAR(mean_ao(scaled_pipeline(technique(plugin), "0.5")), full, 0.02) << plugin;
  }
}

TEST(ReducedResolution, WorksUnderMssaoAndTemporal) {
  const std::string mssao = technique("mssao", ", params: {levels: 3}, base: {plugin: alchemy}");
  EXPECT_NEAR(mean_ao(scaled_pipeline(mssao, "0.5")), mean_ao(scaled_pipeline(mssao, "1")), 0.02);
  const auto temporal = [](const std::string& scale) {
    return scaled_pipeline(technique("gtao", ", params: {slices: 1}"), scale,
                           "  - {name: accumulated, plugin: temporal, scale: " + scale +
                               ", inputs: {ao: ao.ao, depth: gbuffer.depth}}\n",
                           "accumulated.ao");
  };
  EXPECT_NEAR(mean_ao(temporal("0.5"), 6), mean_ao(temporal("1"), 6), 0.02);
}

TEST(ReducedResolution, TheConfigWrittenBackKeepsTheScale) {
  auto run = make_run(scaled_pipeline(technique("sao"), "0.25"));
  const std::string yaml = pipeline_yaml(run->config());
  auto reread = make_run(yaml);
  EXPECT_EQ(reread->config().passes[1].scale.factor, 0.25f);
  EXPECT_EQ(reread->config().passes[2].scale.factor, 0.25f);
  EXPECT_EQ(reread->config().passes[0].scale.factor, 1.0f);
}

TEST(ReducedResolution, TimesTheDownsampleAndTheUpsampleInsideThePasses) {
  auto run = make_run(scaled_pipeline(technique("gtao"), "0.25"));
  run->render(1);
  const FrameTimings& timings = run->renderer().timings();
  EXPECT_EQ(timings.passes[1].sections_ms.count("downsample"), 1u);  // ao: the first pass at its scale
  EXPECT_EQ(timings.passes[1].sections_ms.count("upsample"), 0u);    // read only by the blur at its scale
  EXPECT_EQ(timings.passes[2].sections_ms.count("upsample"), 1u);    // the blur, read at full resolution
  // Nothing reads the AO pass's output at full resolution: it is upsampled only when the host
  // reads it back, after the frame, at the frame's size.
  bool listed = false;
  for (const Renderer::Output& output : run->renderer().outputs())
    if (output.pass == "ao") {
      listed = true;
      EXPECT_EQ(output.texture.width, 96);
    }
  EXPECT_TRUE(listed);
}

// A blend after a blur at half resolution upsamples the blur's AO as it reads it: the blur has no
// upsample of its own, and the final image is the AO the host upsamples for inspection.
TEST(ReducedResolution, TheBlendUpsamplesAScaledInputOnReadingIt) {
  auto run = make_run(scaled_pipeline(technique("gtao"), "0.5") +
                      "  - {name: blend, plugin: blend, params: {mode: ao_only}, inputs: {ao: blur.ao, color: gbuffer.color}}\n");
  run->render(1);
  EXPECT_EQ(run->renderer().timings().passes[2].sections_ms.count("upsample"), 0u);
  Image upsampled;
  for (const Renderer::Output& output : run->renderer().outputs())
    if (output.pass == "blur") upsampled = read_texture(output.texture);
  const Image final_image = read_texture(run->renderer().final_output());
  ASSERT_EQ(upsampled.width, final_image.width);
  double largest = 0.0, darkest = 1.0;
  for (int y = 0; y < upsampled.height; ++y)
    for (int x = 0; x < upsampled.width; ++x) {
      largest = std::max(largest, static_cast<double>(std::abs(final_image.at(x, y) - upsampled.at(x, y))));
      darkest = std::min(darkest, static_cast<double>(final_image.at(x, y)));
    }
  EXPECT_LT(largest, 1e-3);  // the blend's R16F input against the host's R16F target, through RGBA16F
  EXPECT_LT(darkest, 0.9);   // the image has occlusion to compare
}

}  // namespace
}  // namespace aolab::test
