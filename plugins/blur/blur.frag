#version 450 core
// One direction of a separable Gaussian; in bilateral mode taps across a depth edge lose weight,
// so occlusion does not bleed between foreground and background.
uniform sampler2D u_ao;
uniform sampler2D u_depth;
uniform ivec2 u_direction;
uniform int u_radius;
uniform float u_sigma;
uniform int u_mode;  // 0 gaussian, 1 bilateral
uniform float u_depth_tolerance;

layout(location = 0) out float o_ao;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_ao, 0) - 1;
  bool bilateral = u_mode == 1;
  float center_depth = bilateral ? texelFetch(u_depth, pixel, 0).r : 0.0;
  float inverse_two_sigma_squared = 1.0 / (2.0 * u_sigma * u_sigma);

  float sum = 0.0;
  float weight_sum = 0.0;
  for (int i = -u_radius; i <= u_radius; ++i) {
    ivec2 tap = clamp(pixel + i * u_direction, ivec2(0), last);
    float weight = exp(-float(i * i) * inverse_two_sigma_squared);
    if (bilateral) {
      float relative = (texelFetch(u_depth, tap, 0).r - center_depth) / (u_depth_tolerance * center_depth);
      weight *= max(0.0, 1.0 - relative * relative);
    }
    sum += weight * texelFetch(u_ao, tap, 0).r;
    weight_sum += weight;
  }
  o_ao = sum / weight_sum;
}
