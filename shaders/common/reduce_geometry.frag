#version 450 core
// The depth and normal a pass at a fraction of the frame's resolution reads: each texel stands for
// a FACTOR x FACTOR block of the full-resolution G-buffer and takes one texel of it, the one just
// above and right of the block's centre, so it holds a real surface (never a mean across an edge)
// with its own normal. Measured against the block's nearest depth and the MSSAO pyramid's rule
// (the plane's depth at the centre where the block is planar, else the second nearest), it gives
// the lowest error behind silhouettes and overall (docs/results.md) and reads one texel, not all.
// With normals it also writes both as the upsample's key (common/geometry_key.glsl).
#include "common/texel.glsl"
#include "common/geometry_key.glsl"

uniform sampler2D u_full_depth;
uniform sampler2D u_full_normal;

layout(location = 0) out float o_depth;
#ifdef WITH_NORMALS
layout(location = 1) out vec4 o_normal;
layout(location = 2) out uint o_key;
#endif

void main() {
  ivec2 chosen = ivec2(gl_FragCoord.xy) * FACTOR + FACTOR / 2;
  o_depth = texel_at(u_full_depth, chosen).r;
#ifdef WITH_NORMALS
  o_normal = texel_at(u_full_normal, chosen);
  o_key = geometry_key(o_depth, o_normal.xyz);
#endif
}
