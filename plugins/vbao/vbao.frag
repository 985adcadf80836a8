#version 450 core
// Visibility-bitmask AO (Therrien, Levesque, Gilet 2023); docs/techniques/vbao.md derives it.
//
// Slices and taps as gtao's (common/slices.glsl). In slice k the half-disk about n_p, angles h in
// [gamma - pi/2, gamma + pi/2] from v, is split into 32 sectors, the bits of a uint. A tap within
// the radius is a surface `thickness` deep: along the view (the paper's), or along the tap's own
// normal (THICKNESS_ALONG_NORMAL: thickness / |n_tap . v| along the view). It covers the
// directions from its front, D = P - C, to its back, D - t v, and the sectors between their
// coordinates are set by the rounding rule (ROUNDING 0 touched, 1 half covered, 2 fully covered).
// A direction's coordinate is its share of the half-disk below it: of the angle (uniform, the
// paper's), or of the cosine-weighted measure |sin h| cos(h - gamma) dh (COSINE_WEIGHTED), whose
// integral from 0 is gtao's a(h) = (-cos(2 h - gamma) + cos(gamma) + 2 h sin(gamma)) / 4. With w_k
// the slice's weight (1 uniform; |n_p| (cos(gamma) + gamma sin(gamma)), the open half-disk,
// cosine-weighted),
//   AO = sum_k w_k (1 - popcount(bits_k) / 32) / sum_k w_k,
//   output = saturate(1 - (1 - AO) * intensity).
//
// With SECOND_LAYER (depth2 wired), a tap whose pixel has a second surface behind the first has
// two intervals: the first layer's, its back no deeper than the second surface, and the second
// surface's own, as thick by the same rule (along normal2's normal with SECOND_LAYER_NORMAL,
// along the view without it). The space between them is open because nothing sets its sectors.
// A tap with no second surface (sky behind the first) covers what it covers with one layer.
#ifndef SLICES
#define SLICES 1
#endif
#ifndef STEPS
#define STEPS 4
#endif
#ifndef ROUNDING
#define ROUNDING 1
#endif

#include "common/slices.glsl"
#include "common/sampling.glsl"
#include "common/foveation.glsl"
#include "common/input_texel.glsl"

uniform sampler2D u_normal;
#ifdef SECOND_LAYER
uniform sampler2D u_depth2;
#endif
#ifdef SECOND_LAYER_NORMAL
uniform sampler2D u_normal2;
#endif
uniform float u_radius;
uniform float u_thickness;
uniform float u_intensity;
uniform float u_far;

layout(location = 0) out float o_ao;
#ifdef WRITE_BENT_NORMAL
layout(location = 1) out vec4 o_bent_normal;
#endif

const int kSectors = 32;
const float kLeastFacing = 0.05;  // a surface seen more edge-on than this is at most 20 thicknesses deep

void write(float visibility, vec3 bent_normal) {
  o_ao = visibility;
#ifdef WRITE_BENT_NORMAL
  o_bent_normal = vec4(bent_normal, 0.0);
#endif
}

// The cosine-weighted measure of the open half-disk, |n_p| aside.
float open_measure(Slice slice) { return slice.cos_gamma + slice.gamma * slice.sin_gamma; }

// Where the direction at angle h from v (within the half-disk) lies in it, in [0, 1]; `minus_cos`
// is -cos(2 h - gamma), which the taps have without a cosine (sector_coordinate_at_elevation).
float sector_coordinate(float h, float minus_cos, Slice slice) {
#ifdef COSINE_WEIGHTED
  float below_zero = 0.25 * (2.0 * slice.cos_gamma + (2.0 * slice.gamma - kPi) * slice.sin_gamma);  // a(gamma - pi/2)
  float from_zero = 0.25 * (minus_cos + slice.cos_gamma + 2.0 * h * slice.sin_gamma);                // a(h)
  return clamp((below_zero + sign(h) * from_zero) / max(open_measure(slice), 1e-6), 0.0, 1.0);
#else
  return (h - slice.gamma + kHalfPi) / kPi;
#endif
}

// The same for the direction whose elevation e above the tangent on the side `toward` (+1 or -1)
// has the sine `sine` (in [0, 1]): h = gamma + toward (pi/2 - e), and -cos(2 h - gamma) =
// cos(gamma) cos(2 e) + toward sin(gamma) sin(2 e), with cos(2 e) and sin(2 e) from the sine.
float sector_coordinate_at_elevation(float sine, float toward, Slice slice) {
  float h = slice.gamma + toward * short_acos(sine);
  float minus_cos = slice.cos_gamma * (1.0 - 2.0 * sine * sine) +
                    toward * slice.sin_gamma * 2.0 * sine * sqrt(max(1.0 - sine * sine, 0.0));
  return sector_coordinate(h, minus_cos, slice);
}

// The sectors below sector k, bits [0, k).
uint sectors_below(uint k) { return k >= uint(kSectors) ? 0xFFFFFFFFu : (1u << k) - 1u; }

// The sectors between coordinates 0 <= u0 <= u1 <= 1 by the rounding rule. Touching counts from a
// thousandth of a sector, so that a tap on the tangent plane, at the edge but for rounding, sets none.
uint sectors_between(float u0, float u1) {
#if ROUNDING == 0
  const float kSlack = 1e-3;
  uint first = uint(u0 * float(kSectors) + kSlack), end = uint(ceil(u1 * float(kSectors) - kSlack));
#elif ROUNDING == 1
  uint first = uint(u0 * float(kSectors) + 0.5), end = uint(u1 * float(kSectors) + 0.5);
#else
  uint first = uint(ceil(u0 * float(kSectors))), end = uint(u1 * float(kSectors));
#endif
  return sectors_below(end) & ~sectors_below(first);
}

// The sectors a tap covers on the side `toward`, from its front to its back, given the sines of
// their elevations (negative below the tangent, where the half-disk ends).
uint sectors_of(vec2 sines, float toward, Slice slice) {
  vec2 clamped = clamp(sines, 0.0, 1.0);
  float front = sector_coordinate_at_elevation(clamped.x, toward, slice);
  float back = sector_coordinate_at_elevation(clamped.y, toward, slice);
  return sectors_between(min(front, back), max(front, back));
}

// How deep along the view a tap's surface is: `thickness`, or along THICKNESS_ALONG_NORMAL a slab
// that deep along the surface's normal read from `normals`, thickness / |n_tap . v|, at most 20
// times it.
float surface_thickness(sampler2D normals, ivec2 source, vec3 view) {
#ifdef THICKNESS_ALONG_NORMAL
  return u_thickness / max(abs(dot(texel_at(normals, source).xyz, view)), kLeastFacing);
#else
  return u_thickness;
#endif
}

// A surface t deep along the view whose front is D = P - C: the sines of the elevations of its
// front and of its back D - t v above the slice's tangent, sin e = X . n / (|X| |n_p|), and |D|.
vec3 interval_sines(vec3 delta, float thickness, vec3 normal, vec3 view, Slice slice) {
  float distance_squared = dot(delta, delta);
  float back_squared = distance_squared - thickness * (2.0 * dot(delta, view) - thickness);
  float above = dot(delta, normal);
  vec2 inverse_distances = inversesqrt(max(vec2(distance_squared, back_squared), 1e-30));
  vec2 sines = vec2(above, above - thickness * dot(view, normal)) * inverse_distances * slice.inverse_normal_length;
  return vec3(sines, distance_squared * inverse_distances.x);
}

// The sectors the taps on the side `toward` of a slice cover. A tap is a surface
// (surface_thickness) whose front and back elevations (interval_sines) are measured as in gtao,
// exactly 0 for a tap on the tangent plane even when rounding to texel centres moved it out of
// the slice. The back is always the lower one (moving away from the eye lowers a tap), so the
// interval never wraps. A tap counts while it is nearer than the radius. As in gtao, where a tap
// beyond the radius follows one inside it, the interval interpolated between them to the radius
// (linearly in distance) counts too: a surface that reaches past the radius has its farthest
// counted point there, between two taps. With SECOND_LAYER a tap's second surface covers its own
// interval while it is nearer than the radius, and the first surface's back stops at it.
uint side_sectors(vec3 center, vec3 normal, vec3 view, Slice slice, vec2 center_pixel, vec2 direction, float toward,
                  float radius_pixels, int steps, float offset, Unprojection to_view, vec2 last) {
  float nearest_squared = 1e-12 * u_radius * u_radius;
  uint covered = 0u;
  bool previous_inside = false;
  float previous_distance = 0.0;
  vec2 previous_sines = vec2(0.0);
  bool crossed = false;
  vec2 crossing = vec2(0.0);
  for (int j = 0; j < steps; ++j) {
    float tap_depth;
    ivec2 source;
    vec3 delta =
        tap_delta(center, center_pixel, direction, step_reach(j, steps, radius_pixels, offset), to_view, last, tap_depth, source);
    float thickness = surface_thickness(u_normal, source, view);
    // Sky, and a tap clamped back onto the centre texel at the border, tell nothing.
    bool surface = tap_depth < u_far && dot(delta, delta) > nearest_squared;
#ifdef SECOND_LAYER
    float second_depth = texel_at(u_depth2, source).r;
    vec3 tap_point = delta + center;  // points farther along its eye ray scale with their depth
    vec3 second_delta = tap_point * (second_depth / tap_depth) - center;
    bool layered = surface && second_depth < u_far;
    thickness = layered ? min(thickness, length(tap_point) * (second_depth / tap_depth - 1.0)) : thickness;
#ifdef SECOND_LAYER_NORMAL
    vec3 second = interval_sines(second_delta, surface_thickness(u_normal2, source, view), normal, view, slice);
#else
    vec3 second = interval_sines(second_delta, u_thickness, normal, view, slice);
#endif
    covered |= layered && second.z < u_radius ? sectors_of(second.xy, toward, slice) : 0u;
#endif
    vec3 first = interval_sines(delta, thickness, normal, view, slice);
    vec2 sines = first.xy;
    float tap_distance = first.z;
    bool inside = surface && tap_distance < u_radius;
    covered |= inside ? sectors_of(sines, toward, slice) : 0u;
    bool leaves = surface && !inside && previous_inside;
    float toward_radius = (u_radius - previous_distance) / max(tap_distance - previous_distance, 1e-30);
    crossing = leaves ? mix(previous_sines, sines, toward_radius) : crossing;
    crossed = crossed || leaves;
    previous_inside = inside;
    previous_distance = tap_distance;
    previous_sines = sines;
  }
  return covered | (crossed ? sectors_of(crossing, toward, slice) : 0u);  // the last crossing
}

#ifdef WRITE_BENT_NORMAL
// The cosine-weighted sum of the directions a slice's covered sectors hold, |n_p| included: the
// midpoint rule over 32 arcs of equal angle, each counted where its middle lies.
vec3 covered_directions(uint covered, Slice slice, vec3 view) {
  vec3 sum = vec3(0.0);
  for (int m = 0; m < kSectors; ++m) {
    float h = slice.gamma - kHalfPi + kPi * (float(m) + 0.5) / float(kSectors);
    int sector = min(int(sector_coordinate(h, -cos(2.0 * h - slice.gamma), slice) * float(kSectors)), kSectors - 1);
    float weight = ((covered >> uint(sector)) & 1u) != 0u ? abs(sin(h)) * cos(h - slice.gamma) : 0.0;
    sum += weight * (cos(h) * view + sin(h) * slice.side);
  }
  return sum * (kPi / float(kSectors)) * slice.normal_length;
}
#endif

void main() {
  ivec2 pixel = input_texel(u_depth);
  float depth = texelFetch(u_depth, pixel, 0).r;
  vec3 normal = texelFetch(u_normal, input_texel(u_normal), 0).xyz;
  if (!(depth > 0.0 && depth < u_far && dot(normal, normal) > 1e-6)) {
    write(1.0, vec3(0.0));  // sky, or no hemisphere to split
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

  float visible = 0.0;
  float total = 0.0;
  float open = 0.0;  // the cosine-weighted open measure, for the bent normal
  vec3 covered_sum = vec3(0.0);
  for (int k = 0; k < SLICES; ++k, direction = kNextSlice * direction) {
    Slice slice = slice_along(direction, view, normal);
    uint covered = side_sectors(center, normal, view, slice, center_pixel, direction, 1.0, radius_pixels, steps, noise.y,
                                to_view, last) |
                   side_sectors(center, normal, view, slice, center_pixel, -direction, -1.0, radius_pixels, steps, noise.y,
                                to_view, last);
    float open_slice = slice.normal_length * open_measure(slice);
#ifdef COSINE_WEIGHTED
    float weight = open_slice;
#else
    float weight = 1.0;
#endif
    visible += weight * (1.0 - float(bitCount(covered)) / float(kSectors));
    total += weight;
#ifdef WRITE_BENT_NORMAL
    open += open_slice;
    covered_sum += covered_directions(covered, slice, view);
#endif
  }
  float visibility = total > 1e-6 ? clamp(visible / total, 0.0, 1.0) : 1.0;
  // The open directions' sum is that of the whole hemisphere (n times the open measure) less the covered ones'.
  vec3 bent_normal = open * normal - covered_sum;
  bool has_bent = dot(bent_normal, bent_normal) > 1e-12;
  write(clamp(1.0 - (1.0 - visibility) * u_intensity, 0.0, 1.0), has_bent ? normalize(bent_normal) : normal);
}
