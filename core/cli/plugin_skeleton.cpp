#include "cli/plugin_skeleton.hpp"

namespace aolab {
namespace {

constexpr const char* kCmakeLists = R"(cmake_minimum_required(VERSION 3.25)
project(@ID@ LANGUAGES CXX)
find_package(aolab REQUIRED)
aolab_add_plugin(@ID@ @ID@.cpp)
)";

constexpr const char* kDeclarationStart = R"(// @ID@: a screen-space ambient occlusion technique for aolab.
#include <aolab/host.hpp>

namespace {

using namespace aolab;

// Each parameter's role tells the tools what it is for: references are traced at the radius,
// `aolab check` tests that AO darkens with the intensity, and `aolab tune` leaves cost parameters
// (tap counts) where the config sets them.
constexpr ParamInfo kParams[] = {
    {"radius", "Radius", ParamType::Float, 1.0, 0.01, 100.0, "m", ParamRole::Radius,
     "World-space radius of the sampled disk: larger finds farther occluders."},
    {"samples", "Samples", ParamType::Int, 12, 1, 64, "", ParamRole::Cost,
     "Taps per pixel: more lowers noise at a linear cost."},
    {"intensity", "Intensity", ParamType::Float, 1.0, 0.0, 10.0, "", ParamRole::Intensity,
     "Scales the occlusion: higher gives darker AO."},
};
constexpr SlotInfo kInputs[] = {
    {"depth", Format::R32F, 1.0f, false, "Linear view depth."},
    {"normal", Format::RGBA16F, 1.0f, false, "View-space normals."},
};
constexpr SlotInfo kOutputs[] = {{"ao", Format::R16F, 1.0f, false, "Visibility in [0, 1], 1 = unoccluded."}};
)";

constexpr const char* kFullscreenPass = R"(
constexpr char kShader[] = "@ID@/@ID@.frag";
)";

constexpr const char* kMultipass = R"(
// Two draws: the estimate into a pooled target, then a depth-aware blur of it into the output.
class Technique final : public Pass {
 public:
  Technique(Host& host, const PassSetup&)
      : host_(host), estimate_(host.program("@ID@/@ID@.frag")), blur_(host.program("@ID@/@ID@_blur.frag")) {}

  void execute(Frame& frame) override {
    const Texture raw = host_.acquire(Format::R16F, frame.width, frame.height);
    host_.fullscreen(frame, estimate_, {.targets = {raw}});
    host_.fullscreen(frame, blur_, {.textures = {{"raw", raw}}});
    host_.release(raw);
  }

 private:
  Host& host_;
  ProgramId estimate_;
  ProgramId blur_;
};
)";

constexpr const char* kDeclarationEnd = R"(
constexpr PluginDescriptor kDescriptor{
    .abi_version = kAbiVersion,
    .id = "@ID@",
    .version = "0.1",
    .summary = "@ID@ ambient occlusion.",
    .params = kParams, .param_count = std::size(kParams),
    .inputs = kInputs, .input_count = std::size(kInputs),
    .outputs = kOutputs, .output_count = std::size(kOutputs),
    .base_technique = true,  // a wrapper (MSSAO) may run it at any resolution
    .create = @CREATE@, .destroy = destroy_pass};

}  // namespace

AOLAB_PLUGIN(kDescriptor)
)";

constexpr const char* kEstimator = R"(#version 450 core
// @ID@: the obscurance of a disk of taps around each pixel (Alchemy's estimator, McGuire et al.
// 2011). The host binds inputs as u_<slot> and parameters as u_<id>.
#include "common/view_space.glsl"
#include "common/sampling.glsl"

uniform sampler2D u_depth;
uniform sampler2D u_normal;
uniform float u_radius;
uniform int u_samples;
uniform float u_intensity;
uniform float u_proj_scale;
uniform float u_far;

layout(location = 0) out float o_ao;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(u_depth, pixel, 0).r;
  if (depth >= u_far) {
    o_ao = 1.0;  // sky
    return;
  }
  vec2 size = vec2(textureSize(u_depth, 0));
  vec3 center = view_position(gl_FragCoord.xy, depth, size);
  vec3 normal = texelFetch(u_normal, pixel, 0).xyz;
  float disk_pixels = u_proj_scale * u_radius / depth;
  float rotation = rotation_angle(pixel);
  vec2 direction = vec2(cos(rotation), sin(rotation));
  float sum = 0.0;
  for (int i = 0; i < u_samples; ++i) {
    vec2 offset = disk_pixels * vogel_radius(i, u_samples) * direction;  // Vogel's spiral, tap by tap
    direction = kGoldenAngleStep * direction;
    ivec2 tap = clamp(ivec2(gl_FragCoord.xy + offset), ivec2(0), ivec2(size) - 1);
    vec3 v = view_position(vec2(tap) + 0.5, texelFetch(u_depth, tap, 0).r, size) - center;
    sum += max(0.0, dot(v, normal) - 1e-4 * depth) / (dot(v, v) + 1e-4);
  }
  o_ao = clamp(1.0 - 2.0 * u_intensity / float(u_samples) * sum, 0.0, 1.0);
}
)";

constexpr const char* kBlur = R"(#version 450 core
// @ID@'s second pass: a 5x5 blur of the raw estimate that keeps occlusion from crossing depth edges.
uniform sampler2D u_raw;
uniform sampler2D u_depth;
uniform float u_far;

layout(location = 0) out float o_ao;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(u_depth, pixel, 0).r;
  if (depth >= u_far) {
    o_ao = 1.0;  // sky
    return;
  }
  ivec2 last = textureSize(u_raw, 0) - 1;
  float sum = 0.0;
  float weights = 0.0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      ivec2 tap = clamp(pixel + ivec2(dx, dy), ivec2(0), last);
      float weight = max(0.0, 1.0 - abs(texelFetch(u_depth, tap, 0).r - depth) / (0.05 * depth));
      sum += weight * texelFetch(u_raw, tap, 0).r;
      weights += weight;
    }
  o_ao = sum / weights;  // the centre tap always weighs 1
}
)";

constexpr const char* kConfig = R"(# @ID@ on the default contact scene, multiplied into the lit scene.
output: {width: 640, height: 360}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - {name: ao, plugin: @ID@, params: {radius: 1.0}, inputs: {depth: gbuffer.depth, normal: gbuffer.normal}}
  - {name: blend, plugin: blend, inputs: {ao: ao.ao, color: gbuffer.color}}
)";

constexpr const char* kReadme = R"(# @ID@

A screen-space ambient occlusion technique for aolab, built against an
installed aolab (`cmake --install <aolab build> --prefix PREFIX`).

| file | what it is |
|---|---|
| `@ID@.cpp` | the declaration: parameters, inputs, outputs, how the pass runs |
| `@SHADERS@` | the estimator; parameters arrive as `u_<id>`, inputs as `u_<slot>` |
| `@ID@.yaml` | a pipeline that runs it |
| `CMakeLists.txt` | `find_package(aolab)` and `aolab_add_plugin` |

## Build, check, render
```
cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX
cmake --build build
export AOLAB_PLUGIN_PATH=$PWD/build/plugins PATH=PREFIX/bin:$PATH
aolab check @ID@                            # the conformance suite: one line per check, exit 1 on a failure
aolab run @ID@.yaml --out out               # out/final.png, out/timings.json
```

## The edit loop
`aolab run @ID@.yaml --size 320x180 --frames 1 --warmup 0 --dump --watch` (or `aolab view @ID@.yaml`
with a display) re-renders whenever a file changes: a saved shader needs no rebuild (the build links
`build/plugins/shaders/@ID@` to this folder); after editing the `.cpp`, `cmake --build build` and the
new library is loaded. Run `aolab check @ID@` again before you compare it with the others
(`aolab run @ID@.yaml --reference` adds its error against the ray-traced reference).

## Install
`cmake --install build --prefix PREFIX` puts `aolab_@ID@.so` and its shaders where PREFIX's aolab
finds them without AOLAB_PLUGIN_PATH.
)";

std::string replaced(std::string text, std::string_view token, std::string_view value) {
  for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + value.size()))
    text.replace(at, token.size(), value);
  return text;
}

}  // namespace

std::vector<SkeletonFile> plugin_skeleton(std::string_view id, SkeletonKind kind) {
  const bool multipass = kind == SkeletonKind::Multipass;
  const std::string declaration = std::string(kDeclarationStart) + (multipass ? kMultipass : kFullscreenPass) +
                                  replaced(kDeclarationEnd, "@CREATE@",
                                           multipass ? "create_pass<Technique>" : "create_fullscreen_pass<kShader>");
  std::vector<SkeletonFile> files = {
      {"CMakeLists.txt", kCmakeLists},
      {"@ID@.cpp", declaration},
      {"@ID@.frag", kEstimator},
      {"@ID@.yaml", kConfig},
      {"README.md", replaced(kReadme, "@SHADERS@", multipass ? "@ID@.frag`, `@ID@_blur.frag" : "@ID@.frag")},
  };
  if (multipass) files.push_back({"@ID@_blur.frag", kBlur});
  for (SkeletonFile& file : files) {
    file.name = replaced(file.name, "@ID@", id);
    file.text = replaced(file.text, "@ID@", id);
  }
  return files;
}

}  // namespace aolab
