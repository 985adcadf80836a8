#version 450 core
// Alchemy screen-space ambient obscurance (McGuire et al., HPG 2011):
//   A = max(0, 1 - (2 sigma / s) * sum_i max(0, v_i . n - beta * z) / (v_i . v_i + epsilon))^k
// with v_i = P_i - C from the shaded point C to the surface point P_i seen at tap i of a disk of
// world-space radius r around C, n the normal and z the linear depth of C. The paper writes
// "+ z_C beta" with z_C the (negative) camera-space z; with positive depth that is "- beta z".
// NORMAL 0 reads n from the G-buffer; NORMAL 1 takes the face normal from C's screen-space
// derivatives, as SAO does, so the pass needs no normal image.
// With DEPTH_PYRAMID a tap h pixels from the centre reads its depth from the pyramid level for h
// (common/depth_pyramid.glsl), as SAO does, at the full-resolution texel that depth came from.
#include "common/view_space.glsl"
#include "common/sampling.glsl"
#include "common/texel.glsl"
#include "common/foveation.glsl"
#include "common/depth_pyramid.glsl"

#if NORMAL == 0
uniform sampler2D u_normal;
#endif
uniform float u_radius;
uniform float u_sigma;
uniform float u_beta;
uniform float u_epsilon;
uniform float u_proj_scale;
uniform float u_far;

layout(location = 0) out float o_ao;

// The view-space point seen at the texel centred at `tap`: with the pyramid, at the full-resolution
// texel its depth came from.
vec3 tap_position(vec2 tap, float offset_pixels, vec2 scale, vec2 shift) {
#ifdef DEPTH_PYRAMID
  ivec2 source;
  float depth = pyramid_depth(ivec2(tap), offset_pixels, source);
  return view_position(vec2(source) + 0.5, depth, scale, shift);
#else
  return view_position(tap, texel_at_center(u_depth, tap).r, scale, shift);
#endif
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float depth = texel_at_fragment(u_depth).r;
  vec2 size = vec2(textureSize(u_depth, 0));
  vec2 scale = pixel_ray_scale(size), shift = pixel_ray_shift();
  vec3 center = view_position(gl_FragCoord.xy, depth, scale, shift);
#if NORMAL == 0
  vec3 normal = texel_at_fragment(u_normal).xyz;
#else
  vec3 normal = normalize(cross(dFdx(center), dFdy(center)));  // before any branch: needs the whole quad
#endif
  if (depth >= u_far) {
    o_ao = 1.0;  // sky
    return;
  }
  vec2 last_center = size - 0.5;
  float bias = u_beta * depth;
  float disk_pixels = u_proj_scale * u_radius / depth;
  vec2 direction = rotation_direction(pixel);

  // Everything the loop body needs is computed before it, and the tap is kept as its texel's centre
  // (the same texel as the integer clamp to the image, in fewer instructions): the compiler unrolls a
  // loop only while its body times its count stays small, and 14 unrolled taps cost 0.57x the rolled
  // loop's on llvmpipe (docs/foveation.md).
  float sum = 0.0;
  int samples = foveated_count(SAMPLES);
  for (int i = 0; i < samples; ++i) {
    float offset_pixels = disk_pixels * vogel_radius(i, samples);
    vec2 tap = clamp(floor(gl_FragCoord.xy + offset_pixels * direction) + 0.5, vec2(0.5), last_center);
    direction = kGoldenAngleStep * direction;
    vec3 v = tap_position(tap, offset_pixels, scale, shift) - center;
    sum += max(0.0, dot(v, normal) - bias) / (dot(v, v) + u_epsilon);
  }
  float visibility = max(0.0, 1.0 - 2.0 * u_sigma / float(samples) * sum);
  o_ao = pow(visibility, K);  // K compiled in: with the default 1 no pixel pays for pow
}
