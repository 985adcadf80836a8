// A positive float as the 16 bits of a half float and back, with integer operations only: on
// llvmpipe packHalf2x16 costs more than the reads a packed image saves. Rounds to nearest even and
// clamps to the half floats' normal range, which suits a depth (positive, relative precision 2^-11).
const float kSmallestNormalHalf = 6.103515625e-05;  // 2^-14
const float kLargestHalf = 65504.0;
const uint kExponentRebias = 127u - 15u;  // the float's exponent bias minus the half float's

uint half_bits(float positive) {
  uint bits = floatBitsToUint(clamp(positive, kSmallestNormalHalf, kLargestHalf));
  return ((bits + 0xFFFu + ((bits >> 13) & 1u)) >> 13) - (kExponentRebias << 10);
}

// `bits` holds the half float in its low 16 bits, nothing above.
float from_half_bits(uint bits) { return uintBitsToFloat((bits << 13) + (kExponentRebias << 23)); }
