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

// The view-space point seen at `tap`: with the pyramid, at the full-resolution texel its depth came from.
vec3 tap_position(ivec2 tap, float offset_pixels, vec2 size) {
  ivec2 source;
  float depth = pyramid_depth(tap, offset_pixels, source);
  return view_position(vec2(source) + 0.5, depth, size);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float depth = texel_at_fragment(u_depth).r;
  vec2 size = vec2(textureSize(u_depth, 0));
  vec3 center = view_position(gl_FragCoord.xy, depth, size);
#if NORMAL == 0
  vec3 normal = texel_at_fragment(u_normal).xyz;
#else
  vec3 normal = normalize(cross(dFdx(center), dFdy(center)));  // before any branch: needs the whole quad
#endif
  if (depth >= u_far) {
    o_ao = 1.0;  // sky
    return;
  }
  ivec2 last = ivec2(size) - 1;
  float disk_pixels = u_proj_scale * u_radius / depth;
  vec2 direction = rotation_direction(pixel);

  float sum = 0.0;
  int samples = foveated_count(SAMPLES);
  for (int i = 0; i < samples; ++i) {
    float offset_pixels = disk_pixels * vogel_radius(i, samples);
    ivec2 tap = clamp(ivec2(gl_FragCoord.xy + offset_pixels * direction), ivec2(0), last);
    direction = kGoldenAngleStep * direction;
    vec3 v = tap_position(tap, offset_pixels, size) - center;
    sum += max(0.0, dot(v, normal) - u_beta * depth) / (dot(v, v) + u_epsilon);
  }
  float visibility = max(0.0, 1.0 - 2.0 * u_sigma / float(samples) * sum);
  o_ao = pow(visibility, K);  // K compiled in: with the default 1 no pixel pays for pow
}
