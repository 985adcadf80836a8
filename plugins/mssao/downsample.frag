#version 450 core
// One level of the MSSAO geometry pyramid (Hoang & Low 2012): of a 2x2 block, if its depths span
// little, the middle two are averaged (depth and normal); across a depth edge the second nearest
// is kept, so coarse levels never invent surfaces between foreground and background.
uniform sampler2D u_source_depth;
uniform sampler2D u_source_normal;
uniform float u_merge_threshold;

layout(location = 0) out float o_depth;
#ifdef WITH_NORMALS
layout(location = 1) out vec4 o_normal;
#endif

void main() {
  ivec2 last = textureSize(u_source_depth, 0) - 1;
  ivec2 origin = ivec2(gl_FragCoord.xy) * 2;
  ivec2 texel[4] = ivec2[4](min(origin, last), min(origin + ivec2(1, 0), last), min(origin + ivec2(0, 1), last),
                            min(origin + ivec2(1, 1), last));
  float depth[4];
  for (int i = 0; i < 4; ++i) depth[i] = texelFetch(u_source_depth, texel[i], 0).r;

  // Sort the four (depth, texel) pairs nearest first: a five-comparator network.
  const ivec2 kNetwork[5] = ivec2[5](ivec2(0, 1), ivec2(2, 3), ivec2(0, 2), ivec2(1, 3), ivec2(1, 2));
  for (int c = 0; c < 5; ++c) {
    int a = kNetwork[c].x, b = kNetwork[c].y;
    if (depth[b] < depth[a]) {
      float d = depth[a]; depth[a] = depth[b]; depth[b] = d;
      ivec2 t = texel[a]; texel[a] = texel[b]; texel[b] = t;
    }
  }

  bool smooth_block = depth[3] - depth[0] <= u_merge_threshold * depth[0];
  // The harmonic mean: 1/z is what varies linearly across a plane on screen, so the merged depth
  // stays on the surface (an arithmetic mean would sink into it and self-occlude at coarse levels).
  o_depth = smooth_block ? 2.0 / (1.0 / depth[1] + 1.0 / depth[2]) : depth[1];
#ifdef WITH_NORMALS
  vec3 normal = texelFetch(u_source_normal, texel[1], 0).xyz;
  if (smooth_block) normal = normalize(normal + texelFetch(u_source_normal, texel[2], 0).xyz);
  o_normal = vec4(normal, 0.0);
#endif
}
