#version 450 core
// One level of a depth pyramid (SAO's, shared by the techniques that read far taps from coarse
// levels; aolab/depth_pyramid.hpp builds it): each texel takes one of the four texels below it, in
// a rotated-grid pattern, so that coarse levels keep real depths (no averaging across edges).
uniform sampler2D u_depth_pyramid;
uniform int u_source_level;

layout(location = 0) out float o_depth;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_depth_pyramid, u_source_level) - 1;
  ivec2 source = min(pixel * 2 + ivec2(pixel.y & 1, pixel.x & 1), last);
  o_depth = texelFetch(u_depth_pyramid, source, u_source_level).r;
}
