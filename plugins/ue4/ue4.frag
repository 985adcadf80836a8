#version 450 core
// UE4-style ambient occlusion: horizons searched in mirrored direction pairs over depth and the
// G-buffer normal; the angle left open between a pair's two horizon vectors is its visibility.
// docs/techniques/ue4.md derives it and relates it to HBAO and GTAO.
//
// Pair k searches the screen line through the pixel along +d_k and -d_k (angle phi + pi k / P, phi
// a per-pixel rotation). That line and the camera span one plane, the slice, which holds the
// shaded point C and every tap. n_k, the G-buffer normal n projected into the slice, has length
// w_k = |n_k|, and the slice's tangent line through C is perpendicular to it. A tap at P, D = P - C,
// rises above that tangent line by the angle whose sine is
//   s(P) = saturate(((D / |D|) . n / w_k - bias) / (1 - bias))   if |D| < r, else 0
// (r the world-space radius; the bias lifts taps barely above the surface to zero). The horizon on
// each side is the highest tap, h = asin(max_j s(P_j)); both horizon vectors lie in the slice, so
// the angle between them is theta_k = pi - h+ - h-. Then, with P pairs,
//   AO = sum_k w_k theta_k / (pi sum_k w_k),   output = saturate(1 - (1 - AO^power) * intensity).
// The pass compiles the sampling scheme in: PAIRS = max(1, samples / (2 STEPS)),
// STEPS = clamp(min(steps, samples / 2), 1, 4), from the parameters `samples` and `steps`.
#ifndef PAIRS
#define PAIRS 2
#endif
#ifndef STEPS
#define STEPS 2
#endif

#include "common/view_space.glsl"
#include "common/sampling.glsl"
#include "common/foveation.glsl"
#include "common/texel.glsl"
#include "common/depth_pyramid.glsl"

vec2 g_center_pixel;  // the shaded pixel's centre in the depth input: each tap's offset is measured from it

uniform sampler2D u_normal;
uniform float u_radius;
uniform float u_intensity;
uniform float u_power;
uniform float u_bias;
uniform int u_jitter;
uniform float u_proj_scale;
uniform vec2 u_target_size;
uniform float u_far;

layout(location = 0) out float o_ao;

const float kPi = 3.14159265359;

// s(P) for the tap at texel `tap`: 0 for sky, for taps at or beyond the radius and for a tap that
// landed on the centre texel itself.
float elevation(vec3 center, vec3 normal, vec2 lift, ivec2 tap, vec2 depth_size) {
  ivec2 source;
  float tap_depth = pyramid_depth(tap, distance(vec2(tap) + 0.5, g_center_pixel), source);
  vec3 delta = view_position(vec2(source) + 0.5, tap_depth, depth_size) - center;
  float distance2 = dot(delta, delta);
  float radius2 = u_radius * u_radius;
  float sine = dot(delta, normal) * inversesqrt(max(distance2, 1e-30));
  bool counts = tap_depth < u_far && distance2 < radius2 && distance2 > 1e-12 * radius2;
  return counts ? clamp(sine * lift.x - lift.y, 0.0, 1.0) : 0.0;
}

void main() {
  // The output may be smaller or larger than the inputs (a wrapper runs this at other scales):
  // find this fragment's texel in the depth input and work in that input's pixels.
  vec2 depth_size = vec2(textureSize(u_depth, 0));
  vec2 uv = gl_FragCoord.xy / u_target_size;
  ivec2 last = ivec2(depth_size) - 1;
  ivec2 pixel = clamp(ivec2(uv * depth_size), ivec2(0), last);
  float depth = texelFetch(u_depth, pixel, 0).r;
  if (!(depth > 0.0 && depth < u_far)) {
    o_ao = 1.0;  // sky (or no depth written)
    return;
  }
  vec3 normal = textureLod(u_normal, uv, 0.0).xyz;  // the texel under uv (nearest, clamped to the edge)
  float normal_length2 = dot(normal, normal);
  if (!(normal_length2 > 1e-6)) {
    o_ao = 1.0;  // no normal written: nothing to measure horizons against
    return;
  }
  normal *= inversesqrt(normal_length2);
  vec2 center_pixel = vec2(pixel) + 0.5;
  vec3 center = view_position(center_pixel, depth, depth_size);

  // The radius in the depth input's pixels (u_proj_scale is per target pixel).
  float radius_pixels = u_proj_scale * u_radius / depth * (depth_size.y / u_target_size.y);
  g_center_pixel = center_pixel;
  int pairs = foveated_count(PAIRS);
  const int steps = STEPS;
  ivec2 fragment = ivec2(gl_FragCoord.xy);
  float rotation = rotation_angle(fragment);
  // Step offset in (0, 1]: a second noise value (the transposed pixel decorrelates it from the
  // rotation); 1 without jitter, so the last step lands on the radius.
  float offset = u_jitter != 0 ? 1.0 - transposed_rotation_angle(fragment) / kTwoPi : 1.0;

  float open = 0.0;
  float weight = 0.0;
  for (int k = 0; k < pairs; ++k) {
    float angle = rotation + kPi * float(k) / float(pairs);  // pairs cover the half circle
    vec2 direction = vec2(cos(angle), sin(angle));
    // The slice: the plane through the camera, C and the screen line along `direction`.
    vec3 slice_normal = normalize(cross(center, vec3(direction, 0.0)));
    float normal_in_slice = length(normal - dot(normal, slice_normal) * slice_normal);
    // A slice that grazes the surface sees no hemisphere: it gets no weight.
    normal_in_slice = normal_in_slice < 1e-3 ? 0.0 : normal_in_slice;
    // s(P) = saturate(sine * lift.x - lift.y), sine = (D / |D|) . n.
    vec2 lift = vec2(1.0 / max(normal_in_slice, 1e-3), u_bias) / (1.0 - u_bias);
    float sine_forward = 0.0;
    float sine_backward = 0.0;
    for (int j = 0; j < steps; ++j) {
      float reach = max(1.0, radius_pixels * (float(j) + offset) / float(steps));
      vec2 shift = reach * direction;
      // Clamped as floats: a huge radius near the camera must not overflow the integer conversion.
      ivec2 forward = ivec2(clamp(floor(center_pixel + shift), vec2(0.0), vec2(last)));
      ivec2 backward = ivec2(clamp(floor(center_pixel - shift), vec2(0.0), vec2(last)));
      sine_forward = max(sine_forward, elevation(center, normal, lift, forward, depth_size));
      sine_backward = max(sine_backward, elevation(center, normal, lift, backward, depth_size));
    }
    open += normal_in_slice * (kPi - asin(sine_forward) - asin(sine_backward));
    weight += normal_in_slice;
  }
  float visibility = weight > 1e-6 ? clamp(open / (kPi * weight), 0.0, 1.0) : 1.0;
  o_ao = clamp(1.0 - (1.0 - pow(visibility, u_power)) * u_intensity, 0.0, 1.0);
}
