// One depth pyramid level per pixel (aolab/pixel_level.hpp binds the pyramid): a pixel whose taps
// reach `reach` pixels reads every tap from the finest level on which that reach is at most
// u_level_reach texels, so a pixel whose disk is twice as wide (the same radius at twice the
// size) spans the same number of texels, and a pixel that reaches no farther than u_level_reach
// reads full resolution. SAO's pyramid_depth chooses a level per tap instead.
#include "common/depth_pyramid.glsl"

uniform float u_level_reach;

struct PixelLevel {
  int level;
  ivec2 last;  // the level's last texel
};

PixelLevel pixel_level(float reach_pixels) {
  int level = int(clamp(ceil(log2(reach_pixels / u_level_reach)), 0.0, float(u_levels - 1)));
  return PixelLevel(level, textureSize(u_depth_pyramid, level) - 1);
}

// The depth the pixel's level holds over the full-resolution texel `tap`, and (`source`) the
// full-resolution texel it was taken from, so that the tap's position is exact. The downsample's
// choice of child is followed back down as in depth_pyramid.glsl's pyramid_depth.
float level_depth(PixelLevel pixel, ivec2 tap, out ivec2 source) {
  ivec2 texel = min(tap >> pixel.level, pixel.last);
  ivec2 parity = texel & 1;
  source = (texel << pixel.level) + parity.yx * ((2 << pixel.level) / 3) + parity * ((1 << pixel.level) / 3);
  return texelFetch(u_depth_pyramid, texel, pixel.level).r;
}
