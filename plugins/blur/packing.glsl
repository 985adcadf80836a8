// A pixel's (occlusion, depth) in 32 bits, as the horizontal pass's target holds it: occlusion in
// [0, 1] as 16-bit fixed point in the low half (steps of 1/65535, finer than a half float's near
// 1; 0 stays exactly 0), depth as a half float in the high half, rounded to nearest even and
// clamped to the half floats' normal range. Integer operations only: on llvmpipe packHalf2x16
// costs the horizontal pass more than the reads the packed target saves.
const float kSmallestNormalHalf = 6.103515625e-05;  // 2^-14
const float kLargestHalf = 65504.0;
const uint kExponentRebias = 127u - 15u;  // the float's exponent bias minus the half float's

uint packed_tap(vec2 tap) {
  uint occlusion = uint(clamp(tap.x, 0.0, 1.0) * 65535.0 + 0.5);
  uint bits = floatBitsToUint(clamp(tap.y, kSmallestNormalHalf, kLargestHalf));
  uint depth = ((bits + 0xFFFu + ((bits >> 13) & 1u)) >> 13) - (kExponentRebias << 10);
  return occlusion | (depth << 16);
}

vec2 unpacked_tap(uint tap) {
  return vec2(float(tap & 0xFFFFu) * (1.0 / 65535.0), uintBitsToFloat(((tap >> 16) << 13) + (kExponentRebias << 23)));
}
