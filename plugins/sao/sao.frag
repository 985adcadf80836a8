#version 450 core
// Scalable Ambient Obscurance (McGuire, Mara, Luebke, HPG 2012), from depth alone.
// Position C from depth, normal n from the screen-space derivatives of C. Taps on a spiral of
// TURNS turns, rotated per pixel; tap i at offset h_i = disk * (i + 0.5) / s pixels reads the
// pyramid level clamp(floor(log2 h_i) - 3, 0, levels - 1), so far taps touch few cache lines.
// Per tap, with v = P - C:   f = max(0, 1 - v.v / r^2) * max(0, (v.n - beta) / sqrt(v.v + eps))
// (a cosine, scale-free, fading to zero at the radius: the falloff that softens sharp corners),
// and A = max(0, 1 - (2 sigma / s') * sum f)^k, Alchemy's normalisation, over the s' taps that
// land inside the rendered frame: what lies beyond it is unknown, so it neither occludes nor
// counts (repeating the edge pixel there would invent an occluder at every border).
#include "common/view_space.glsl"
#include "common/sampling.glsl"
#include "common/foveation.glsl"
#include "common/depth_pyramid.glsl"

uniform float u_radius;
uniform float u_sigma;
uniform float u_beta;
uniform float u_k;
uniform float u_proj_scale;
uniform float u_far;

layout(location = 0) out float o_ao;

const float kEpsilon = 0.001;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_depth, 0) - 1;
  vec2 size = vec2(last + 1);
  float depth = texelFetch(u_depth, pixel, 0).r;
  vec3 center = view_position(gl_FragCoord.xy, depth, size);
  // Derivatives before any branch: they need the whole 2x2 quad.
  vec3 normal = normalize(cross(dFdx(center), dFdy(center)));
  if (depth >= u_far) {
    o_ao = 1.0;  // sky
    return;
  }

  float disk_pixels = u_proj_scale * u_radius / depth;
  float inverse_radius_squared = 1.0 / (u_radius * u_radius);
  // The spiral advances by a fixed angle per tap: rotate the direction instead of calling cos/sin.
  int samples = foveated_count(SAMPLES);
  float step_angle = kTwoPi * float(TURNS) / float(samples);
  mat2 step_rotation = mat2(cos(step_angle), sin(step_angle), -sin(step_angle), cos(step_angle));
  float first_angle = kTwoPi * 0.5 * float(TURNS) / float(samples) + rotation_angle(pixel);
  vec2 direction = vec2(cos(first_angle), sin(first_angle));
  float sum = 0.0, inside = 0.0;
  for (int i = 0; i < samples; ++i) {
    float alpha = (float(i) + 0.5) / float(samples);
    float offset_pixels = max(alpha * disk_pixels, 0.75);
    ivec2 unclamped = ivec2(floor(gl_FragCoord.xy + offset_pixels * direction));
    ivec2 tap = clamp(unclamped, ivec2(0), last);
    direction = step_rotation * direction;
    float on_frame = float(tap == unclamped);
    vec3 v = view_position(vec2(tap) + 0.5, pyramid_depth(tap, offset_pixels), size) - center;
    float vv = dot(v, v);
    sum += on_frame * max(0.0, 1.0 - vv * inverse_radius_squared) * max(0.0, (dot(v, normal) - u_beta) * inversesqrt(vv + kEpsilon));
    inside += on_frame;
  }
  o_ao = pow(max(0.0, 1.0 - 2.0 * u_sigma / max(inside, 1.0) * sum), u_k);
}
