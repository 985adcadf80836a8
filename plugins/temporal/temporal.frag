#version 450 core
// Temporal accumulation. The pixel's point is taken to the previous frame's screen; the history
// texel there (nearest, so nothing is blended across an edge) is kept when the depth it stored
// matches the point's depth in that frame within the tolerance, else the pixel starts afresh.
// Kept histories are averaged with the new frame, 1/n for the n-th frame, until 1/n reaches alpha.
#include "common/view_space.glsl"

uniform sampler2D u_ao;
uniform sampler2D u_depth;
uniform sampler2D u_history;  // r: AO, g: frames averaged, b: depth
uniform mat4 u_inv_view;
uniform mat4 u_prev_view;
uniform mat4 u_prev_view_projection;
uniform vec2 u_target_size;
uniform float u_far;
uniform float u_alpha;
uniform float u_depth_tolerance;
uniform int u_has_history;

layout(location = 0) out float o_ao;
layout(location = 1) out vec4 o_history;

// The history texel this pixel's point was seen in, if it saw the same surface; else w < 0.
vec4 reprojected_history(vec3 view_point) {
  vec4 world = u_inv_view * vec4(view_point, 1.0);
  vec4 clip = u_prev_view_projection * world;
  if (u_has_history == 0 || clip.w <= 0.0) return vec4(-1.0);
  vec2 pixel = (clip.xy / clip.w * 0.5 + 0.5) * u_target_size;
  if (any(lessThan(pixel, vec2(0.0))) || any(greaterThanEqual(pixel, u_target_size))) return vec4(-1.0);
  vec4 history = texelFetch(u_history, ivec2(pixel), 0);
  float expected_depth = -(u_prev_view * world).z;
  if (abs(history.b - expected_depth) > u_depth_tolerance * expected_depth) return vec4(-1.0);
  return vec4(history.rg, 0.0, 1.0);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(u_depth, pixel, 0).r;
  float ao = texelFetch(u_ao, pixel, 0).r;
  if (depth >= u_far * 0.9999) {  // sky: nothing to accumulate
    o_ao = ao;
    o_history = vec4(ao, 0.0, depth, 0.0);
    return;
  }
  vec4 history = reprojected_history(view_position(gl_FragCoord.xy, depth, u_target_size));
  float frames = history.w < 0.0 ? 1.0 : min(history.g + 1.0, 1.0 / u_alpha);
  float blended = history.w < 0.0 ? ao : mix(history.r, ao, 1.0 / frames);
  o_ao = blended;
  o_history = vec4(blended, frames, depth, 0.0);
}
