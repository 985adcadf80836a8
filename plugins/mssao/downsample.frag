#version 450 core
// One level of the MSSAO geometry pyramid. Hoang & Low (2012) average the middle two of a 2x2
// block's depths when the block spans little depth and keep the second nearest across an edge.
// Here "spans little" is "is planar": 1/z is affine across a plane on screen, so on a plane
// 1/z00 + 1/z11 = 1/z10 + 1/z01. A planar block gets the depth whose 1/z is the block's mean (the
// plane at the block centre, exactly; a span test sends grazing floors down the edge branch, whose
// off-centre depth then self-occludes); a block across an edge keeps the paper's second nearest,
// so coarse levels never invent surfaces between foreground and background.
#include "common/texel.glsl"

uniform sampler2D u_source_depth;
uniform sampler2D u_source_normal;
uniform float u_merge_threshold;

layout(location = 0) out float o_depth;
#ifdef WITH_NORMALS
layout(location = 1) out vec4 o_normal;
#endif

void main() {
  // The block's four depths in one gather; beyond an odd-sized source's last row or column, the
  // gather and texel_at read the edge texel.
  ivec2 origin = ivec2(gl_FragCoord.xy) * 2;
  ivec2 texel[4] = ivec2[4](origin, origin + ivec2(1, 0), origin + ivec2(0, 1), origin + ivec2(1, 1));
  vec4 block = textureGather(u_source_depth, vec2(origin + 1) / vec2(textureSize(u_source_depth, 0)));
  float depth[4] = float[4](block.w, block.z, block.x, block.y);  // the gather's order: (0,1) (1,1) (1,0) (0,0)
  vec4 inverse = 1.0 / vec4(depth[0], depth[1], depth[2], depth[3]);
  float mean_inverse = 0.25 * (inverse.x + inverse.y + inverse.z + inverse.w);
  bool planar = abs((inverse.x + inverse.w) - (inverse.y + inverse.z)) <= u_merge_threshold * mean_inverse;

  // Sort the four (depth, texel) pairs nearest first: a five-comparator network.
  const ivec2 kNetwork[5] = ivec2[5](ivec2(0, 1), ivec2(2, 3), ivec2(0, 2), ivec2(1, 3), ivec2(1, 2));
  for (int c = 0; c < 5; ++c) {
    int a = kNetwork[c].x, b = kNetwork[c].y;
    if (depth[b] < depth[a]) {
      float d = depth[a]; depth[a] = depth[b]; depth[b] = d;
      ivec2 t = texel[a]; texel[a] = texel[b]; texel[b] = t;
    }
  }

  o_depth = planar ? 1.0 / mean_inverse : depth[1];
#ifdef WITH_NORMALS
  vec3 normal = texel_at(u_source_normal, texel[1]).xyz;
  if (planar) normal = normalize(normal + texel_at(u_source_normal, texel[2]).xyz);
  o_normal = vec4(normal, 0.0);
#endif
}
