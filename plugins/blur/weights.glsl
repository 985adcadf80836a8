// The blur of one pixel along one direction from its 2 RADIUS + 1 taps (occlusion = 1 - AO,
// depth), tap RADIUS being the pixel itself: Gaussian weights and, in bilateral mode (BILATERAL),
// a fall-off with the depth difference relative to the pixel's, so occlusion does not bleed
// between foreground and background. RADIUS and SIGMA are compiled in: the loop unrolls and the
// Gaussian weights become constants. The mean is taken of occlusion, so where every tap is
// unoccluded (sky, open floor) the sum is exactly 0 and the result exactly 0 (AO 1), whatever
// the rounding of the weights.
uniform float u_depth_tolerance;

const int kTaps = 2 * RADIUS + 1;

float blurred_occlusion(vec2 taps[kTaps]) {
  float center_depth = taps[RADIUS].y;
#ifdef BILATERAL
  float inverse_tolerance = 1.0 / (u_depth_tolerance * center_depth);
#endif
  float sum = 0.0;
  float weight_sum = 0.0;
  for (int t = 0; t < kTaps; ++t) {
    float weight = exp(-float((t - RADIUS) * (t - RADIUS)) / (2.0 * SIGMA * SIGMA));
#ifdef BILATERAL
    float relative = (taps[t].y - center_depth) * inverse_tolerance;
    weight *= max(0.0, 1.0 - relative * relative);
#endif
    sum += weight * taps[t].x;
    weight_sum += weight;
  }
  return sum / weight_sum;
}
