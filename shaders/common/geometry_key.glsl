// A reduced texel's depth and normal in one 32-bit word, so that the upsample reads those of the
// four texels around a pixel in one gather: the depth as a half float in the low 16 bits
// (common/half_bits.glsl; the upsample compares depths to 10 %), the view-space normal's x and y
// as two 8-bit fixed-point numbers above. Its z is taken as the positive root: a surface seen from
// the camera faces it, and where perspective shows one a little beyond 90 degrees from the view
// axis, the z it loses is small. On llvmpipe this decodes in a third of the octahedral decode's time.
#include "common/half_bits.glsl"

uint geometry_key(float depth, vec3 normal) {
  uvec2 xy = uvec2(clamp(normal.xy * 0.5 + 0.5, 0.0, 1.0) * 255.0 + 0.5);
  return half_bits(depth) | (xy.x << 16) | (xy.y << 24);
}

float key_depth(uint key) { return from_half_bits(key & 0xFFFFu); }

vec3 key_normal(uint key) {
  vec2 xy = vec2((key >> 16) & 0xFFu, key >> 24) * (2.0 / 255.0) - 1.0;
  return vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));
}
