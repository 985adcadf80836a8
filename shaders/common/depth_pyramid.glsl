// Reading a pass's depth taps (aolab/depth_pyramid.hpp, the parameter `levels`). With
// DEPTH_PYRAMID, a tap h pixels from the centre reads level clamp(floor(log2 h) - 3, 0, levels - 1),
// so taps nearer than 16 px read full resolution and farther ones a level whose texels are at most
// an eighth of their distance. Without it (levels 1) there is no pyramid: every tap reads the
// depth input at full resolution.
#include "common/texel.glsl"

uniform sampler2D u_depth;

#ifdef DEPTH_PYRAMID
uniform sampler2D u_depth_pyramid;
uniform int u_levels;

const int kLogMaxOffset = 3;

int pyramid_level(float offset_pixels) { return clamp(findMSB(int(offset_pixels)) - kLogMaxOffset, 0, u_levels - 1); }

// The texel of `level` over the full-resolution texel `tap`. A level's size is rounded down, so
// the last rows and columns of an image whose size is no multiple of 2^level have none: they
// read the level's last texel rather than outside the texture. The size is GL's, max(1, size >>
// level), from level 0's: llvmpipe's textureSize takes one level for all the pixels it shades
// together, and taps of one pixel and its neighbours read different levels.
ivec2 pyramid_texel(ivec2 tap, int level) {
  return min(tap >> level, max(textureSize(u_depth_pyramid, 0) >> level, ivec2(1)) - 1);
}
#endif

// The depth over the full-resolution texel `tap`, `offset_pixels` from the pixel's centre.
float pyramid_depth(ivec2 tap, float offset_pixels) {
#ifdef DEPTH_PYRAMID
  int level = pyramid_level(offset_pixels);
  return texelFetch(u_depth_pyramid, pyramid_texel(tap, level), level).r;
#else
  return texel_at(u_depth, tap).r;
#endif
}

// As pyramid_depth, and the full-resolution texel that depth was taken from, for a technique that
// needs the tap's exact position. The downsample takes child 2 t + (t.y & 1, t.x & 1) of texel t
// (GL's level sizes halve rounding down, so its clamp never binds); followed back down `level`
// levels the parities add alternately, (y, x, y, ...) into x, in closed form.
float pyramid_depth(ivec2 tap, float offset_pixels, out ivec2 source) {
#ifdef DEPTH_PYRAMID
  int level = pyramid_level(offset_pixels);
  ivec2 texel = pyramid_texel(tap, level);
  ivec2 parity = texel & 1;
  source = (texel << level) + parity.yx * ((2 << level) / 3) + parity * ((1 << level) / 3);
  return texelFetch(u_depth_pyramid, texel, level).r;
#else
  source = tap;
  return texel_at(u_depth, tap).r;
#endif
}
