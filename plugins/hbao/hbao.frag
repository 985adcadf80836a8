#version 450 core
// Horizon-based AO (Bavoil & Sainz 2008); docs/techniques/hbao.md states it exactly.
//
// Elevations are measured from the image plane: a view-space vector D rises by the angle whose
// sine is D.z / |D| (+z points at the eye). Along each of DIRECTIONS screen directions (rotated
// per pixel), the tangent elevation t is that of the surface's tangent along the direction (from
// the G-buffer normal), raised by the angle bias. STEPS taps march outward (the first jittered
// per pixel); a tap at distance r < R whose elevation h exceeds the highest so far, h_max
// (starting at t), adds W(r) (sin h - sin h_max), W(r) = 1 - r^2 / R^2, and becomes h_max. Then
//   AO = 1 - intensity * mean over directions of the sum,   clamped to [0, 1].
#ifndef DIRECTIONS
#define DIRECTIONS 4
#endif
#ifndef STEPS
#define STEPS 4
#endif

#include "common/view_space.glsl"
#include "common/sampling.glsl"
#include "common/foveation.glsl"
#include "common/texel.glsl"
#include "common/input_texel.glsl"
#include "common/depth_pyramid.glsl"

uniform sampler2D u_normal;
uniform float u_radius;
uniform float u_angle_bias;
uniform float u_intensity;
uniform float u_far;

layout(location = 0) out float o_ao;

const float kHalfPi = 1.57079632679;

// The sine of the elevation of the surface's tangent along the screen direction `direction`: the
// line where the tangent plane meets the slice (the plane through the eye, C and the screen line),
// oriented to move along +direction on screen.
float tangent_sine(vec3 center, vec3 normal, vec2 direction) {
  vec3 screen = vec3(direction, 0.0);
  vec3 tangent = cross(normal, cross(center, screen));
  vec3 view = normalize(-center);
  float along = dot(tangent, screen - dot(screen, view) * view);
  float tangent_length = length(tangent);
  if (!(tangent_length > 1e-6)) return 0.0;  // the slice is the tangent plane: a grazing view
  return sign(along) * tangent.z / tangent_length;
}

// The attenuated rise of the horizon over the taps along `direction`. A tap's texel centre lies a
// little off the screen line; its elevation is corrected by the tangent's change between the two
// screen directions, so taps on the tangent plane never rise above it.
float occlusion_along(vec3 center, vec3 normal, vec2 center_pixel, vec2 direction, float radius_pixels, float offset) {
  vec2 depth_size = vec2(textureSize(u_depth, 0));
  vec2 last = depth_size - 1.0;
  float tangent = tangent_sine(center, normal, direction);
  float highest = sin(min(asin(clamp(tangent, -1.0, 1.0)) + radians(u_angle_bias), kHalfPi));
  float occlusion = 0.0;
  float radius2 = u_radius * u_radius;
  for (int j = 0; j < STEPS; ++j) {
    float reach = max(1.0, radius_pixels * (float(j) + offset) / float(STEPS));
    ivec2 tap = ivec2(clamp(floor(center_pixel + reach * direction), vec2(0.0), last));
    ivec2 source;
    float tap_depth = pyramid_depth(tap, reach, source);
    vec2 tap_pixel = vec2(source) + 0.5;
    vec3 delta = view_position(tap_pixel, tap_depth, depth_size) - center;
    float distance2 = dot(delta, delta);
    if (!(tap_depth < u_far && distance2 < radius2 && distance2 > 1e-12 * radius2)) continue;
    float tap_tangent = tangent_sine(center, normal, normalize(tap_pixel - center_pixel));
    float sine = delta.z * inversesqrt(distance2) - (tap_tangent - tangent);
    if (sine > highest) {
      occlusion += (1.0 - distance2 / radius2) * (sine - highest);
      highest = sine;
    }
  }
  return occlusion;
}

void main() {
  ivec2 pixel = input_texel(u_depth);
  float depth = texelFetch(u_depth, pixel, 0).r;
  vec3 normal = texelFetch(u_normal, input_texel(u_normal), 0).xyz;
  if (!(depth > 0.0 && depth < u_far && dot(normal, normal) > 1e-6)) {
    o_ao = 1.0;  // sky, or no normal to take the tangents from
    return;
  }
  normal = normalize(normal);
  vec2 depth_size = vec2(textureSize(u_depth, 0));
  vec2 center_pixel = vec2(pixel) + 0.5;
  vec3 center = view_position(center_pixel, depth, depth_size);
  float radius_pixels = pixels_in_input(u_radius, depth, depth_size);
  vec2 noise = interleaved_4x4_pair(interleaved_4x4(ivec2(gl_FragCoord.xy)));  // rotation, first step
  float occlusion = 0.0;
  int directions = foveated_count(DIRECTIONS);
  for (int k = 0; k < directions; ++k) {
    float angle = kTwoPi * (float(k) + noise.x) / float(directions);
    occlusion += occlusion_along(center, normal, center_pixel, vec2(cos(angle), sin(angle)), radius_pixels, noise.y);
  }
  o_ao = clamp(1.0 - u_intensity * occlusion / float(directions), 0.0, 1.0);
}
