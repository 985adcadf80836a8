#version 450 core
// One direction of a separable Gaussian; in bilateral mode (BILATERAL defined) taps across a
// depth edge lose weight, so occlusion does not bleed between foreground and background.
// RADIUS and SIGMA are compiled in: the loop unrolls and the Gaussian weights become constants.
uniform sampler2D u_ao;
uniform sampler2D u_depth;
uniform ivec2 u_direction;
uniform float u_depth_tolerance;

const float kInverseTwoSigmaSquared = 1.0 / (2.0 * SIGMA * SIGMA);

layout(location = 0) out float o_ao;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_ao, 0) - 1;
#ifdef BILATERAL
  float center_depth = texelFetch(u_depth, pixel, 0).r;
  float inverse_tolerance = 1.0 / (u_depth_tolerance * center_depth);
#endif

  float sum = 0.0;
  float weight_sum = 0.0;
  for (int i = -RADIUS; i <= RADIUS; ++i) {
    ivec2 tap = clamp(pixel + i * u_direction, ivec2(0), last);
    float weight = exp(-float(i * i) * kInverseTwoSigmaSquared);
#ifdef BILATERAL
    float relative = (texelFetch(u_depth, tap, 0).r - center_depth) * inverse_tolerance;
    weight *= max(0.0, 1.0 - relative * relative);
#endif
    sum += weight * texelFetch(u_ao, tap, 0).r;
    weight_sum += weight;
  }
  o_ao = sum / weight_sum;
}
