#version 450 core
// Ground-truth AO (Jimenez, Wu, Pesce, Jarabo 2016); docs/techniques/gtao.md derives it.
//
// Slice k is the plane through the eye, the shaded point C and the screen line along the
// direction d_k at angle pi (k + xi) / SLICES (xi a 4x4 interleaved rotation). In it, angles are
// measured from the view vector v (C to the eye), positive toward +d_k. n_p is the normal projected
// into the slice, gamma its angle. On each side STEPS taps find the highest horizon within the
// radius, h1 toward -d_k and h2 toward +d_k, clamped to the hemisphere about n_p: with e the
// horizon's elevation above the slice's tangent, h2 = gamma + pi/2 - e+ and h1 = gamma - pi/2 + e-.
// The cosine-weighted visible arc between them is, in closed form,
//   arc = a(h1) + a(h2),   a(h) = (-cos(2 h - gamma) + cos(gamma) + 2 h sin(gamma)) / 4,
// and cos(gamma) + gamma sin(gamma) for the whole open half-disk. Then
//   AO = sum_k |n_p| arc_k / sum_k |n_p| (cos(gamma_k) + gamma_k sin(gamma_k)),
//   output = saturate(1 - (1 - AO) * intensity).
// (The paper divides by the slice count, which the denominator tends to; see the page.)
#ifndef SLICES
#define SLICES 2
#endif
#ifndef STEPS
#define STEPS 4
#endif

#include "common/view_space.glsl"
#include "common/sampling.glsl"
#include "common/input_texel.glsl"
#include "common/depth_pyramid.glsl"

uniform sampler2D u_depth;
uniform sampler2D u_normal;
uniform float u_radius;
uniform float u_falloff;
uniform float u_thickness;
uniform float u_intensity;
uniform float u_far;

layout(location = 0) out float o_ao;
#ifdef WRITE_BENT_NORMAL
layout(location = 1) out vec4 o_bent_normal;
#endif

const float kPi = 3.14159265359;
const float kHalfPi = 1.57079632679;

void write(float visibility, vec3 bent_normal) {
  o_ao = visibility;
#ifdef WRITE_BENT_NORMAL
  o_bent_normal = vec4(bent_normal, 0.0);
#endif
}

// The elevation of the highest horizon above the tangent on the side of `direction`, as its sine
// (D . n / (|D| |n_p|), the ue4 plugin's form: exactly 0 for taps on the tangent plane, even those
// that rounding to texel centres moved out of the slice). A tap counts while it is nearer than the
// radius, fading to the tangent over the last `falloff` fraction of it; a counted tap lower than
// the horizon so far pulls it down by `thickness` (what was seen so far may be thin). Far taps
// read coarse pyramid levels (common/depth_pyramid.glsl).
float horizon_sine(vec3 center, vec3 normal, float normal_length, vec2 center_pixel, vec2 direction,
                   float radius_pixels, float offset) {
  vec2 depth_size = vec2(textureSize(u_depth, 0));
  vec2 last = depth_size - 1.0;
  float fade_length = max(u_falloff * u_radius, 1e-20);
  float horizon = 0.0;
  for (int j = 0; j < STEPS; ++j) {
    float reach = max(1.0, radius_pixels * (float(j) + offset) / float(STEPS));
    // Clamped as floats: a huge radius near the camera must not overflow the integer conversion.
    ivec2 tap = ivec2(clamp(floor(center_pixel + reach * direction), vec2(0.0), last));
    ivec2 source;
    float tap_depth = pyramid_depth(tap, reach, source);
    vec3 delta = view_position(vec2(source) + 0.5, tap_depth, depth_size) - center;
    float distance = length(delta);
    // Sky, and a tap clamped back onto the centre texel at the border, tell nothing.
    if (!(tap_depth < u_far && distance > 1e-6 * u_radius)) continue;
    float weight = clamp((u_radius - distance) / fade_length, 0.0, 1.0);
    float tap_sine = weight * clamp(dot(delta, normal) / (distance * normal_length), -1.0, 1.0);
    if (weight > 0.0) horizon = tap_sine > horizon ? tap_sine : mix(horizon, tap_sine, u_thickness);
  }
  return max(horizon, 0.0);  // the hemisphere about n_p
}

// a(h) of the header: the cosine-weighted arc between the view vector and the horizon h.
float half_arc(float horizon, float gamma) {
  return 0.25 * (-cos(2.0 * horizon - gamma) + cos(gamma) + 2.0 * horizon * sin(gamma));
}

void main() {
  ivec2 pixel = input_texel(u_depth);
  float depth = texelFetch(u_depth, pixel, 0).r;
  vec3 normal = texelFetch(u_normal, input_texel(u_normal), 0).xyz;
  if (!(depth > 0.0 && depth < u_far && dot(normal, normal) > 1e-6)) {
    write(1.0, vec3(0.0));  // sky, or nothing to measure horizons against
    return;
  }
  normal = normalize(normal);
  vec2 depth_size = vec2(textureSize(u_depth, 0));
  vec2 center_pixel = vec2(pixel) + 0.5;
  vec3 center = view_position(center_pixel, depth, depth_size);
  vec3 view = normalize(-center);
  float radius_pixels = pixels_in_input(u_radius, depth, depth_size);
  vec2 noise = interleaved_4x4_pair(interleaved_4x4(ivec2(gl_FragCoord.xy)));  // rotation, step offset

  float visible = 0.0;
  float open = 0.0;
  vec3 bent_change = vec3(0.0);
  for (int k = 0; k < SLICES; ++k) {
    float angle = kPi * (float(k) + noise.x) / float(SLICES);
    vec2 direction = vec2(cos(angle), sin(angle));
    // The slice's unit vector perpendicular to v on the side of +d, and its normal.
    vec3 screen = vec3(direction, 0.0);
    vec3 side = normalize(screen - dot(screen, view) * view);
    vec3 axis = cross(side, view);
    vec3 projected_normal = normal - dot(normal, axis) * axis;
    float normal_length = length(projected_normal);
    float gamma = sign(dot(projected_normal, side)) *
                  acos(clamp(dot(projected_normal, view) / max(normal_length, 1e-6), 0.0, 1.0));
    float forward = horizon_sine(center, normal, max(normal_length, 1e-3), center_pixel, direction, radius_pixels, noise.y);
    float backward = horizon_sine(center, normal, max(normal_length, 1e-3), center_pixel, -direction, radius_pixels, noise.y);
    float h2 = gamma + kHalfPi - asin(forward);
    float h1 = gamma - kHalfPi + asin(backward);
    float arc = normal_length * (half_arc(h1, gamma) + half_arc(h2, gamma));
    float open_arc = normal_length * (cos(gamma) + gamma * sin(gamma));
    visible += arc;
    open += open_arc;
    // The arc's bisector, less what the open half-disk would give (along n_p), so that an open
    // surface bends nothing whatever the slices.
    float middle = 0.5 * (h1 + h2);
    bent_change += arc * (cos(middle) * view + sin(middle) * side) - open_arc * (cos(gamma) * view + sin(gamma) * side);
  }
  float visibility = open > 1e-6 ? clamp(visible / open, 0.0, 1.0) : 1.0;
  vec3 bent_normal = open * normal + bent_change;
  bool has_bent = dot(bent_normal, bent_normal) > 1e-12;
  write(clamp(1.0 - (1.0 - visibility) * u_intensity, 0.0, 1.0), has_bent ? normalize(bent_normal) : normal);
}
