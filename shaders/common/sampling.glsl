// Sampling patterns shared by the AO techniques.
const float kTwoPi = 6.28318530718;
const float kGoldenAngle = 2.39996322973;

// A per-pixel rotation in [0, 2pi): interleaved gradient noise (Jimenez 2014), which spreads
// neighbouring pixels' patterns evenly so a small blur removes the structure.
float rotation_angle(ivec2 pixel) {
  return kTwoPi * fract(52.9829189 * fract(dot(vec2(pixel), vec2(0.06711056, 0.00583715))));
}

// Tap i of n on a unit disk, Vogel's spiral (golden-angle increments, area-uniform radii).
vec2 vogel_disk(int i, int n, float rotation) {
  float radius = sqrt((float(i) + 0.5) / float(n));
  float angle = float(i) * kGoldenAngle + rotation;
  return radius * vec2(cos(angle), sin(angle));
}
