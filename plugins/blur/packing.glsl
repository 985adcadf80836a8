// A pixel's (occlusion, depth) in 32 bits, as the horizontal pass's target holds it: occlusion in
// [0, 1] as 16-bit fixed point in the low half (steps of 1/65535, finer than a half float's near
// 1; 0 stays exactly 0), depth as a half float in the high half (common/half_bits.glsl).
#include "common/half_bits.glsl"

uint packed_tap(vec2 tap) {
  uint occlusion = uint(clamp(tap.x, 0.0, 1.0) * 65535.0 + 0.5);
  return occlusion | (half_bits(tap.y) << 16);
}

vec2 unpacked_tap(uint tap) { return vec2(float(tap & 0xFFFFu) * (1.0 / 65535.0), from_half_bits(tap >> 16)); }
