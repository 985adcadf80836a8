#version 450 core
// The half-resolution level of the depth input that common/half_depth.glsl reads: texel t takes
// full-resolution texel 2 t + (t.y & 1, t.x & 1), as common/depth_downsample.frag does for a level of
// the pyramid, so it keeps real depths; read through texel_at (half a texelFetch's cost on
// llvmpipe). A level's size is rounded down, so that texel is always inside the image.
#include "common/texel.glsl"

uniform sampler2D u_depth;

layout(location = 0) out float o_depth;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  o_depth = texel_at(u_depth, pixel * 2 + ivec2(pixel.y & 1, pixel.x & 1)).r;
}
