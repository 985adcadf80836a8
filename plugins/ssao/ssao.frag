#version 450 core
// Classic normal-oriented hemisphere SSAO (Crytek 2007, as the tutorials teach it);
// docs/techniques/ssao.md states it exactly.
//
// SAMPLES kernel points fill the hemisphere about the normal: point i has the direction of a
// spherical Fibonacci set (azimuth i times the golden angle, cosine (i + 0.5) / SAMPLES) and the
// length mix(0.1, 1, u_i^2) with u_i the radical inverse of i, so they crowd toward the centre.
// A 4x4 noise tile rotates the kernel about the normal per pixel. Sample S = C + R * point; the
// scene at S's screen position occludes it when it lies in front of S by more than the bias, its
// weight the range check smoothstep(0, 1, R / |z_C - z_scene|) (far foreground counts little).
//   AO = saturate(1 - intensity * (sum of weights) / SAMPLES)
// The scene's depth at S's exact screen position comes from the tangent plane of the texel it falls
// in (its depth and normal), so flat surfaces stay unoccluded at any resolution and view.
#ifndef SAMPLES
#define SAMPLES 16
#endif

#include "common/view_space.glsl"
#include "common/sampling.glsl"
#include "common/foveation.glsl"
#include "common/texel.glsl"
#include "common/input_texel.glsl"
#include "common/depth_pyramid.glsl"

vec2 g_center_pixel;  // the shaded pixel's centre in the depth input: each tap's offset is measured from it

uniform sampler2D u_normal;
uniform float u_radius;
uniform float u_bias;
uniform float u_intensity;
uniform float u_far;

layout(location = 0) out float o_ao;

// Kernel point i of n in the frame (tangent, bitangent, normal) = (x, y, z).
vec3 kernel_point(int i, int n) {
  float cosine = (float(i) + 0.5) / float(n);
  float sine = sqrt(1.0 - cosine * cosine);
  float azimuth = float(i) * kGoldenAngle;
  float scale = float(bitfieldReverse(uint(i))) * 2.3283064e-10;  // radical inverse of i in [0, 1)
  return mix(0.1, 1.0, scale * scale) * vec3(sine * cos(azimuth), sine * sin(azimuth), cosine);
}

// Linear depth of the scene along the eye ray through `point`: the tangent plane of the texel the
// ray falls in (the texel's own depth where the ray runs along that plane). Far for sky.
float scene_depth(vec3 point, vec2 depth_size) {
  ivec2 texel = ivec2(clamp(floor(screen_position(point, depth_size)), vec2(0.0), depth_size - 1.0));
  // The texel becomes the one the depth came from.
  float depth = pyramid_depth(texel, distance(vec2(texel) + 0.5, g_center_pixel), texel);
  vec3 normal = texelFetch(u_normal, texel, 0).xyz;
  vec3 surface = view_position(vec2(texel) + 0.5, depth, depth_size);
  float facing = dot(normal, point);
  if (!(depth < u_far) || abs(facing) < 1e-6 * length(point)) return depth;
  return -point.z * dot(normal, surface) / facing;
}

void main() {
  ivec2 pixel = input_texel(u_depth);
  float depth = texelFetch(u_depth, pixel, 0).r;
  vec3 normal = texelFetch(u_normal, input_texel(u_normal), 0).xyz;
  if (!(depth > 0.0 && depth < u_far && dot(normal, normal) > 1e-6)) {
    o_ao = 1.0;  // sky, or no normal to orient the kernel
    return;
  }
  normal = normalize(normal);
  vec2 depth_size = vec2(textureSize(u_depth, 0));
  vec3 center = view_position(vec2(pixel) + 0.5, depth, depth_size);
  g_center_pixel = vec2(pixel) + 0.5;
  // The kernel's frame, rotated about the normal by the noise tile.
  float rotation = kTwoPi * (float(interleaved_4x4(ivec2(gl_FragCoord.xy))) + 0.5) / 16.0;
  vec3 helper = abs(normal.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 tangent = normalize(cross(helper, normal));
  tangent = cos(rotation) * tangent + sin(rotation) * cross(normal, tangent);
  mat3 frame = mat3(tangent, cross(normal, tangent), normal);

  float occlusion = 0.0;
  int samples = foveated_count(SAMPLES);
  for (int i = 0; i < samples; ++i) {
    vec3 sample_point = center + u_radius * (frame * kernel_point(i, samples));
    float sample_depth = -sample_point.z;
    float surface_depth = scene_depth(sample_point, depth_size);
    float range = smoothstep(0.0, 1.0, u_radius / max(abs(depth - surface_depth), 1e-20));
    occlusion += surface_depth <= sample_depth - u_bias ? range : 0.0;
  }
  o_ao = clamp(1.0 - u_intensity * occlusion / float(samples), 0.0, 1.0);
}
