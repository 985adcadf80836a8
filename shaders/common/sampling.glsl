// Sampling patterns shared by the AO techniques.
const float kTwoPi = 6.28318530718;
const float kGoldenAngle = 2.39996322973;

// The target pixel where the visible frame starts, (0, 0) without a guard band (set by the host).
// The noise below is keyed on a pixel's place in the visible frame, so a guard band moves no pattern.
uniform ivec2 u_visible_origin;

// Interleaved gradient noise (Jimenez 2014) in [0, 1), which spreads neighbouring pixels' values
// evenly so a small blur removes the structure.
float gradient_noise(ivec2 visible_pixel) {
  return fract(52.9829189 * fract(dot(vec2(visible_pixel), vec2(0.06711056, 0.00583715))));
}

// A per-pixel rotation in [0, 2pi) for the target pixel `pixel`.
float rotation_angle(ivec2 pixel) { return kTwoPi * gradient_noise(pixel - u_visible_origin); }
// (cos, sin) of rotation_angle(pixel), within 1e-6. The angle is taken to (-pi, pi] and halved;
// the half angle's cosine and sine are Taylor polynomials (to x^12 and x^11) and the double-angle
// formulas give the result: a fifth of the instructions of llvmpipe's general cos and sin.
vec2 rotation_direction(ivec2 pixel) {
  float turns = gradient_noise(pixel - u_visible_origin);
  float half_angle = 0.5 * kTwoPi * (turns - round(turns));  // in [-pi/2, pi/2]
  float x2 = half_angle * half_angle;
  float c = 1.0 / 479001600.0;  // 1 / 12!, then down the even factorials
  c = c * x2 - 1.0 / 3628800.0;
  c = c * x2 + 1.0 / 40320.0;
  c = c * x2 - 1.0 / 720.0;
  c = c * x2 + 1.0 / 24.0;
  c = c * x2 - 1.0 / 2.0;
  c = c * x2 + 1.0;
  float s = -1.0 / 39916800.0;  // -1 / 11!, then down the odd factorials
  s = s * x2 + 1.0 / 362880.0;
  s = s * x2 - 1.0 / 5040.0;
  s = s * x2 + 1.0 / 120.0;
  s = s * x2 - 1.0 / 6.0;
  s = (s * x2 + 1.0) * half_angle;
  return vec2(c * c - s * s, 2.0 * c * s);
}
// A second one, decorrelated from rotation_angle's: the transposed pixel's.
float transposed_rotation_angle(ivec2 pixel) { return kTwoPi * gradient_noise((pixel - u_visible_origin).yx); }

// Vogel's spiral on a unit disk (golden-angle increments, area-uniform radii), walked tap by tap:
// tap i of n is vogel_radius(i, n) * direction_i, with direction_0 = (cos, sin) of the pixel's
// rotation and direction_{i+1} = kGoldenAngleStep * direction_i, so no tap pays for cos and sin
// (in a loop with a constant count the radii are constants too).
const mat2 kGoldenAngleStep = mat2(cos(kGoldenAngle), sin(kGoldenAngle), -sin(kGoldenAngle), cos(kGoldenAngle));

float vogel_radius(int i, int n) { return sqrt((float(i) + 0.5) / float(n)); }

// The frame index where a temporal pass accumulates frames, else 0 (set by the host).
uniform int u_frame;

// Interleaved 4x4 noise: each pixel of a 4x4 block gets its own index in [0, 16), ordered as a
// Bayer matrix so that neighbours differ by much; a 4x4 average sees every index once. Frame f
// XORs the index with f's 4-bit radical inverse, so at each pixel the first 2^k frames' indices
// are evenly spaced (2 frames half a cycle apart, 4 a quarter...), and frame 0 changes nothing.
int interleaved_4x4(ivec2 pixel) {
  ivec2 visible_pixel = pixel - u_visible_origin;
  ivec2 low = visible_pixel & 1;
  ivec2 high = (visible_pixel >> 1) & 1;
  int fine = ((low.x ^ low.y) << 1) | low.y;
  int coarse = ((high.x ^ high.y) << 1) | high.y;
  return ((fine << 2) | coarse) ^ (bitfieldReverse(u_frame & 15) >> 28 & 15);
}

// Where frame f puts a pair inside its stratum: the middle at frame 0, then the R2 sequence
// (Roberts 2018), so frames accumulated over a 4x4 block see new rotations and jitters rather
// than the same 16 pairs permuted.
vec2 stratum_offset() { return fract(0.5 + float(u_frame) * vec2(0.7548776662, 0.5698402910)); }

// Two values in (0, 1) for a 4x4 index: index i's (i + o.x) / 16 and its 4-bit radical inverse
// (plus o.y), o the frame's stratum_offset. Over the 16 indices the pairs are a Hammersley set:
// every cell of a 4x4 grid over the unit square holds one pair, so a rotation and a jitter are
// never both repeated.
vec2 interleaved_4x4_pair(int index) {
  int reversed = bitfieldReverse(index) >> 28 & 15;
  return (vec2(index, reversed) + stratum_offset()) / 16.0;
}
