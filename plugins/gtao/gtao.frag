#version 450 core
// Ground-truth AO (Jimenez, Wu, Pesce, Jarabo 2016); docs/techniques/gtao.md derives it.
//
// Slice k is the plane through the eye, the shaded point C and the screen line along the
// direction d_k at angle pi (k + xi) / SLICES (xi a 4x4 interleaved rotation). In it, angles are
// measured from the view vector v (C to the eye), positive toward +d_k. n_p is the normal projected
// into the slice, gamma its angle. On each side STEPS taps find the highest horizon within the
// radius, as its elevation e above the slice's tangent (e- toward -d_k, e+ toward +d_k), clamped to
// the hemisphere about n_p: the horizons are h2 = gamma + pi/2 - e+ and h1 = gamma - pi/2 + e-.
// The cosine-weighted visible arc between them is, in closed form,
//   arc = a(h1) + a(h2),   a(h) = (-cos(2 h - gamma) + cos(gamma) + 2 h sin(gamma)) / 4,
// and cos(gamma) + gamma sin(gamma) for the whole open half-disk. Then
//   AO = sum_k |n_p| arc_k / sum_k |n_p| (cos(gamma_k) + gamma_k sin(gamma_k)),
//   output = saturate(1 - (1 - AO) * intensity).
// (The paper divides by the slice count, which the denominator tends to; see the page.)
// With the horizons written through e, cos(2 h - gamma) = -cos(gamma -+ 2 e) expands into cos and
// sin of gamma (the projected normal's components) and of 2 e (from sin e), so a slice needs no
// cos or sin, and gamma and e themselves come from a short acos.
//
// With SECOND_LAYER (depth2 wired), a tap whose pixel has a second surface behind the first is
// no longer a height field there: its first-layer surface is a band of u_layer_thickness along the
// tap's eye ray, the space from the band's back to the second surface is open, and the second
// surface, within the radius, is the height field below. So a side has its horizon (everything
// below it blocked) and one floating band of blocked elevations above it, whose arc is subtracted.
// Bands of several taps that overlap merge; of two apart the wider is kept; a band that reaches
// down to the horizon raises it. A tap with no second surface (sky behind the first) stays a
// height field as without depth2.
#ifndef SLICES
#define SLICES 2
#endif
#ifndef STEPS
#define STEPS 4
#endif

#include "common/slices.glsl"
#include "common/sampling.glsl"
#include "common/foveation.glsl"
#include "common/input_texel.glsl"

uniform sampler2D u_normal;
uniform sampler2D u_depth2;
uniform float u_layer_thickness;
uniform float u_radius;
uniform float u_falloff;
uniform float u_thickness;
uniform float u_intensity;
uniform float u_far;

layout(location = 0) out float o_ao;
#ifdef WRITE_BENT_NORMAL
layout(location = 1) out vec4 o_bent_normal;
#endif

const vec2 kNoBand = vec2(2.0, -2.0);  // (lower, upper) sines; empty while lower > upper

void write(float visibility, vec3 bent_normal) {
  o_ao = visibility;
#ifdef WRITE_BENT_NORMAL
  o_bent_normal = vec4(bent_normal, 0.0);
#endif
}

// The sine of the elevation of `delta` above the tangent plane, as horizon_sine takes it.
float slice_sine(vec3 delta, vec3 normal, float inverse_normal_length) {
  return clamp(dot(delta, normal) * inversesqrt(max(dot(delta, delta), 1e-30)) * inverse_normal_length, -1.0, 1.0);
}

// Two blocked bands as one: their union where they overlap, else the wider.
vec2 merged_band(vec2 kept, vec2 band) {
  bool overlap = band.x <= kept.y && kept.x <= band.y;
  vec2 wider = band.y - band.x > kept.y - kept.x ? band : kept;
  return overlap ? vec2(min(kept.x, band.x), max(kept.y, band.y)) : wider;
}

// 4 a(h) of the side toward sigma (+1: +d, -1: -d) whose horizon is at sine `sine` above the
// tangent: the cosine-weighted arc from the view vector down to it.
float four_arc(float sine, float sigma, Slice slice) {
  float elevation = kHalfPi - short_acos(sine);
  float sin_double = 2.0 * sine * sqrt(max(1.0 - sine * sine, 0.0));
  return slice.cos_gamma * (2.0 - 2.0 * sine * sine) + sigma * slice.sin_gamma * sin_double +
         2.0 * (slice.gamma + sigma * (kHalfPi - elevation)) * slice.sin_gamma;
}

// 4 times the cosine-weighted arc a floating band hides on the side toward sigma.
float four_band_arc(vec2 band, float sigma, Slice slice) {
  return band.x < band.y ? four_arc(band.x, sigma, slice) - four_arc(band.y, sigma, slice) : 0.0;
}

// The sine of the highest horizon's elevation above the tangent on the side of `direction`,
// D . n / (|D| |n_p|) (the ue4 plugin's form: exactly 0 for taps on the tangent plane, even those
// that rounding to texel centres moved out of the slice). A tap counts while it is nearer than the
// radius, fading to the tangent over the last `falloff` fraction of it; a counted tap lower than
// the horizon so far pulls it down by `thickness` (what was seen so far may be thin). Without a
// falloff, where a tap beyond the radius follows one inside it, the sine interpolated between them
// to the radius (linearly in distance) counts too: a wall or floor that reaches past the radius has
// its highest point within it there, between two taps. With DEPTH_PYRAMID, far taps read
// coarse pyramid levels (common/depth_pyramid.glsl). The loop has no branch. With SECOND_LAYER,
// `band` is the side's floating band above the horizon (kNoBand for none).
float horizon_sine(vec3 center, vec3 normal, float inverse_normal_length, vec2 center_pixel, vec2 direction,
                   float reaches[STEPS], int steps, Unprojection to_view, vec2 last, out vec2 band) {
  float inverse_fade = 1.0 / max(u_falloff * u_radius, 1e-20);
  float nearest_squared = 1e-12 * u_radius * u_radius;
  float horizon = 0.0;
  float crossing_horizon = 0.0;
  bool previous_inside = false;
  float previous_distance = 0.0;
  float previous_sine = 0.0;
  band = kNoBand;
  SideTaps taps = side_taps(center, center_pixel, direction, reaches, steps, to_view, last);
  for (int j = 0; j < steps; ++j) {
    vec3 delta = taps.deltas[j];
    float tap_depth = taps.depths[j];
    ivec2 source = taps.sources[j];
    float distance_squared = dot(delta, delta);
    float inverse_distance = inversesqrt(max(distance_squared, 1e-30));
    float tap_distance = distance_squared * inverse_distance;
    float weight = clamp((u_radius - tap_distance) * inverse_fade, 0.0, 1.0);
    float sine = clamp(dot(delta, normal) * inverse_distance * inverse_normal_length, -1.0, 1.0);
    float tap_sine = weight * sine;
    // Sky, and a tap clamped back onto the centre texel at the border, tell nothing.
    bool surface = tap_depth < u_far && distance_squared > nearest_squared;
    bool inside = surface && weight > 0.0;
    bool layered = false;
    float candidate = tap_sine;  // what the tap offers the horizon, and whether it counts
    bool counts = inside;
#ifdef SECOND_LAYER
    float second_depth = texel_at(u_depth2, source).r;
    layered = surface && second_depth < u_far;
    vec3 tap_point = delta + center;  // points farther along its eye ray scale with their depth
    float back_sine = weight * slice_sine(tap_point * (1.0 + u_layer_thickness / tap_depth) - center, normal,
                                          inverse_normal_length);
    vec3 second_delta = tap_point * (second_depth / tap_depth) - center;
    float second_distance = length(second_delta);
    float second_weight = clamp((u_radius - second_distance) * inverse_fade, 0.0, 1.0);
    band = inside && layered ? merged_band(band, vec2(back_sine, tap_sine)) : band;
    candidate = layered ? second_weight * slice_sine(second_delta, normal, inverse_normal_length) : candidate;
    counts = layered ? second_weight > 0.0 : counts;
#endif
    float lowered = candidate > horizon ? candidate : mix(horizon, candidate, u_thickness);
    horizon = counts ? lowered : horizon;
    inside = inside && !layered;  // a height-field tap, whose radius crossing counts
    bool leaves = surface && !layered && !inside && previous_inside;
    float toward = (u_radius - previous_distance) / max(tap_distance - previous_distance, 1e-30);
    crossing_horizon = leaves ? mix(previous_sine, sine, toward) : crossing_horizon;
    previous_inside = inside;
    previous_distance = tap_distance;
    previous_sine = sine;
  }
  horizon = u_falloff == 0.0 ? max(horizon, crossing_horizon) : horizon;  // the last crossing
  horizon = max(horizon, 0.0);  // the hemisphere about n_p
  horizon = band.x <= horizon ? max(horizon, band.y) : horizon;
  band = vec2(max(band.x, horizon), band.y);
  return horizon;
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
  vec2 last = depth_size - 1.0;
  Unprojection to_view = unprojection(depth_size);
  vec2 center_pixel = vec2(pixel) + 0.5;
  vec3 center = view_point(pixel, depth, to_view);
  vec3 view = normalize(-center);
  float radius_pixels = pixels_in_input(u_radius, depth, depth_size);
  vec2 noise = interleaved_4x4_pair(interleaved_4x4(ivec2(gl_FragCoord.xy)));  // rotation, step offset
  vec2 direction = first_slice_direction(noise.x);
  int steps = foveated_count(STEPS);
  float reaches[STEPS] = step_reaches(steps, radius_pixels, noise.y);

  float visible = 0.0;
  float open = 0.0;
  vec3 bent_change = vec3(0.0);
  for (int k = 0; k < SLICES; ++k, direction = kNextSlice * direction) {
    Slice slice = slice_along(direction, view, normal);
    vec2 forward_band, backward_band;
    float forward = horizon_sine(center, normal, slice.inverse_normal_length, center_pixel, direction, reaches, steps,
                                 to_view, last, forward_band);
    float backward = horizon_sine(center, normal, slice.inverse_normal_length, center_pixel, -direction, reaches, steps,
                                  to_view, last, backward_band);
    // Elevations e = asin(sine) = pi/2 - acos(sine); cos(2 e) and sin(2 e) from the sine itself.
    float elevation_forward = kHalfPi - short_acos(forward);
    float elevation_backward = kHalfPi - short_acos(backward);
    vec2 cos_double = 1.0 - 2.0 * vec2(forward, backward) * vec2(forward, backward);
    vec2 sin_double = 2.0 * vec2(forward, backward) * sqrt(max(1.0 - vec2(forward, backward) * vec2(forward, backward), 0.0));
    // 4 (a(h1) + a(h2)) with h2 = gamma + pi/2 - e+ and h1 = gamma - pi/2 + e-.
    float four_arcs = slice.cos_gamma * (cos_double.x + cos_double.y) + slice.sin_gamma * (sin_double.x - sin_double.y) +
                      2.0 * slice.cos_gamma +
                      (4.0 * slice.gamma + 2.0 * (elevation_backward - elevation_forward)) * slice.sin_gamma;
#ifdef SECOND_LAYER
    four_arcs -= four_band_arc(forward_band, 1.0, slice) + four_band_arc(backward_band, -1.0, slice);
#endif
    float arc = slice.normal_length * 0.25 * four_arcs;
    float open_arc = slice.normal_length * (slice.cos_gamma + slice.gamma * slice.sin_gamma);
    visible += arc;
    open += open_arc;
#ifdef WRITE_BENT_NORMAL
    // The arc's bisector, less what the open half-disk would give (along n_p), so that an open
    // surface bends nothing whatever the slices.
    float middle = slice.gamma + 0.5 * (elevation_backward - elevation_forward);
    bent_change += arc * (cos(middle) * view + sin(middle) * slice.side) -
                   open_arc * (slice.cos_gamma * view + slice.sin_gamma * slice.side);
#endif
  }
  float visibility = open > 1e-6 ? clamp(visible / open, 0.0, 1.0) : 1.0;
  vec3 bent_normal = open * normal + bent_change;
  bool has_bent = dot(bent_normal, bent_normal) > 1e-12;
  write(clamp(1.0 - (1.0 - visibility) * u_intensity, 0.0, 1.0), has_bent ? normalize(bent_normal) : normal);
}
