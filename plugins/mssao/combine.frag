#version 450 core
// Merges one MSSAO level with the levels coarser than it, upsampled with a bilateral filter
// (bilinear weights times depth and normal similarity), carrying two numbers up the pyramid in
// occlusion terms (O = 1 - visibility):
//   weighted (the study):      S = sum_l w_l O_l                    final visibility 1 - S
//   hoang_low (Hoang & Low):   M = max_l O_l, S = sum_{l>0} O_l     final 1 - (1 - M)(1 - S / (L - 1))
// Levels run coarsest first; at the finest level (FINAL) the visibility is written. FINAL,
// COARSER (a coarser level exists) and HOANG_LOW are compiled in, so no pixel pays for branches.
#include "common/octahedral.glsl"
#include "common/texel.glsl"

uniform sampler2D u_ao;
uniform sampler2D u_depth;
uniform sampler2D u_normal;
uniform sampler2D u_coarse_depth;
uniform sampler2D u_coarse_carry;  // (M, S, the coarse level's normal as octahedral_encode gives it)
uniform int u_levels;
uniform float u_weight;
uniform float u_depth_tolerance;
uniform float u_far;

layout(location = 0) out vec4 o_result;  // carry: (M, S, this level's normal encoded); final: visibility

// Bilateral upsampling of the coarser level's carry at this pixel. A coarse texel is two reads:
// its depth and its carry, which holds the coarse level's normal beside (M, S).
vec2 coarse_carry(ivec2 pixel, float depth, vec3 normal) {
  vec2 coarse_size = vec2(textureSize(u_coarse_carry, 0));
  vec2 position = (vec2(pixel) + 0.5) * coarse_size / vec2(textureSize(u_depth, 0)) - 0.5;
  ivec2 base = ivec2(floor(position));
  vec2 f = position - vec2(base);
  float inverse_tolerance = 1.0 / (u_depth_tolerance * depth);
  vec2 sum = vec2(0.0), bilinear_sum = vec2(0.0);
  float weight_sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    ivec2 corner = ivec2(i & 1, i >> 1);
    ivec2 texel = base + corner;
    float bilinear = (corner.x == 1 ? f.x : 1.0 - f.x) * (corner.y == 1 ? f.y : 1.0 - f.y);
    float relative = (texel_at(u_coarse_depth, texel).r - depth) * inverse_tolerance;
    float weight = bilinear * max(0.0, 1.0 - relative * relative);
    vec4 coarse = texel_at(u_coarse_carry, texel);
#ifdef WITH_NORMALS
    float facing = max(0.0, dot(normal, octahedral_decode(coarse.zw)));
    facing *= facing;
    weight *= facing * facing;
#endif
    sum += weight * coarse.xy;
    bilinear_sum += bilinear * coarse.xy;
    weight_sum += weight;
  }
  // Where no coarse texel resembles this one (a thin feature lost in the pyramid), fall back to bilinear.
  return weight_sum > 1e-4 ? sum / weight_sum : bilinear_sum;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float depth = texel_at(u_depth, pixel).r;
  vec3 normal = vec3(0.0);
#ifdef WITH_NORMALS
  normal = texel_at(u_normal, pixel).xyz;
#endif
  float occlusion = 1.0 - texel_at(u_ao, pixel).r;
#ifdef COARSER
  vec2 coarser = coarse_carry(pixel, depth, normal);
#else
  vec2 coarser = vec2(0.0);
#endif
  float max_occlusion = max(occlusion, coarser.x);
#if !defined(HOANG_LOW)
  float sum = coarser.y + u_weight * occlusion;
#elif defined(FINAL)
  float sum = coarser.y;  // the mean runs over the coarser levels only
#else
  float sum = coarser.y + occlusion;
#endif

#ifdef FINAL
#ifdef HOANG_LOW
  float combined = 1.0 - (1.0 - max_occlusion) * (1.0 - sum / float(max(u_levels - 1, 1)));
#else
  float combined = sum;
#endif
  // Sky stays unoccluded even where the upsampling reaches it from geometry beside it.
  o_result = vec4(depth >= u_far ? 1.0 : clamp(1.0 - combined, 0.0, 1.0));
#else
  o_result = vec4(max_occlusion, sum, octahedral_encode(normal));
#endif
}
