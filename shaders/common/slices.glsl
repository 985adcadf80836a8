// The slices of the horizon estimators (gtao, vbao; docs/techniques/gtao.md derives them). Slice k
// is the plane through the eye, the shaded point C and the screen line along the direction d_k at
// angle pi (k + xi) / SLICES; in it, angles are measured from the view vector v (C to the eye),
// positive toward +d_k, and n_p, the normal projected into it, has angle gamma. Along each side
// `steps` depth taps (STEPS, or fewer where the pass is foveated) sit at
// max(1 px, radius_pixels (j + offset) / steps) from the pixel centre.
// With DEPTH_PYRAMID, far taps read the depth pyramid (common/depth_pyramid.glsl).
#include "common/view_space.glsl"
#include "common/texel.glsl"
#include "common/depth_pyramid.glsl"

const float kPi = 3.14159265359;
const float kHalfPi = 1.57079632679;

// acos to within 7e-5 rad: a square root and a cubic (Abramowitz and Stegun 4.4.45) instead of the
// library's longer polynomial; the error is far below what the taps resolve.
float short_acos(float x) {
  float a = min(abs(x), 1.0);
  float angle = sqrt(1.0 - a) * (1.5707288 + a * (-0.2121144 + a * (0.0742610 - 0.0187293 * a)));
  return x < 0.0 ? kPi - angle : angle;
}

// Where a tap's texel centre and depth put it in view space: view_position with its divisions
// folded into a per-pixel scale and offset (view_space.glsl).
struct Unprojection {
  vec2 scale;
  vec2 offset;
};

Unprojection unprojection(vec2 size) {
  vec2 focal = vec2(u_projection[0][0], u_projection[1][1]);
  vec2 skew = vec2(u_projection[2][0], u_projection[2][1]);
  vec2 scale = 2.0 / (size * focal);
  return Unprojection(scale, (skew - 1.0) / focal + 0.5 * scale);
}

vec3 view_point(ivec2 texel, float depth, Unprojection to_view) {
  return vec3(depth * (vec2(texel) * to_view.scale + to_view.offset), -depth);
}

// A slice: `side` its unit vector perpendicular to v toward +d, and the normal projected into it,
// by its length and the cosine, sine and angle gamma of its direction from v.
struct Slice {
  vec3 side;
  float normal_length;
  float inverse_normal_length;
  float cos_gamma;
  float sin_gamma;
  float gamma;
};

Slice slice_along(vec2 direction, vec3 view, vec3 normal) {
  vec3 screen = vec3(direction, 0.0);
  vec3 side = normalize(screen - dot(screen, view) * view);
  vec3 axis = cross(side, view);
  vec3 projected_normal = normal - dot(normal, axis) * axis;
  float normal_length = length(projected_normal);
  float inverse_normal_length = 1.0 / max(normal_length, 1e-3);
  float cos_gamma = clamp(dot(projected_normal, view) * inverse_normal_length, 0.0, 1.0);
  float sin_gamma = clamp(dot(projected_normal, side) * inverse_normal_length, -1.0, 1.0);
  return Slice(side, normal_length, inverse_normal_length, cos_gamma, sin_gamma, sign(sin_gamma) * short_acos(cos_gamma));
}

// The first slice's screen direction, at angle pi rotation / SLICES; each next one pi / SLICES
// further is kNextSlice times the one before.
vec2 first_slice_direction(float rotation) {
  float angle = kPi * rotation / float(SLICES);
  return vec2(cos(angle), sin(angle));
}
const float kSliceAngle = kPi / float(SLICES);
const mat2 kNextSlice = mat2(cos(kSliceAngle), sin(kSliceAngle), -sin(kSliceAngle), cos(kSliceAngle));

// How far tap j (0 .. steps - 1) lies from the pixel centre, in pixels.
float step_reach(int j, int steps, float radius_pixels, float offset) {
  return max(1.0, radius_pixels * (float(j) + offset) / float(steps));
}

// All of them (steps at most STEPS), the same on every side of every slice: a pixel whose tap loops
// unroll computes them once and its loops only read them. (In a loop that does not unroll, reading
// an array costs more than computing the reach.)
float[STEPS] step_reaches(int steps, float radius_pixels, float offset) {
  float reaches[STEPS];
  for (int j = 0; j < steps; ++j) reaches[j] = step_reach(j, steps, radius_pixels, offset);
  return reaches;
}

// The depth of the texel `reach` pixels from the centre along `direction`, the full-resolution
// texel `source` it was taken from (itself unless a pyramid level was read), and D = P - C, P the
// view-space point there.
vec3 tap_delta(vec3 center, vec2 center_pixel, vec2 direction, float reach, Unprojection to_view, vec2 last,
               out float tap_depth, out ivec2 source) {
  // Clamped as floats: a huge radius near the camera must not overflow the integer conversion.
  ivec2 tap = ivec2(clamp(center_pixel + reach * direction, vec2(0.0), last));
  tap_depth = pyramid_depth(tap, reach, source);
  return view_point(source, tap_depth, to_view) - center;
}

// The taps of one side of a slice, tap_delta's for each of `reaches`. A technique gathers them in
// this loop before its own loop over them: the compiler unrolls a loop only while its body times
// its count stays small, and two short loops unroll further than the one they would make (gtao:
// cheaper at 4 steps and more; vbao's longer body does not unroll at 4 either way, and reads from
// arrays in a rolled loop cost more than they save).
struct SideTaps {
  vec3 deltas[STEPS];
  float depths[STEPS];
  ivec2 sources[STEPS];
};

SideTaps side_taps(vec3 center, vec2 center_pixel, vec2 direction, float reaches[STEPS], int steps,
                   Unprojection to_view, vec2 last) {
  SideTaps taps;
  for (int j = 0; j < steps; ++j)
    taps.deltas[j] = tap_delta(center, center_pixel, direction, reaches[j], to_view, last, taps.depths[j], taps.sources[j]);
  return taps;
}
