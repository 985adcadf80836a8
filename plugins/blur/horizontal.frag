#version 450 core
// The horizontal pass of the separable blur (blur/weights.glsl has the filter). A fragment of a
// target half as wide as the image blurs two pixels, 2x and 2x + 1, and writes (their AO, their
// depths), so that each tap of the vertical pass is one read for its column pair.
//
// The two fragments of a 2x2 quad that are horizontal neighbours cover four pixels, whose taps
// span 2 RADIUS + 4 texels of a row: each fragment reads half of them, the left one the first
// half, and takes the other half from its neighbour through the fine derivative (v + dFdxFine(v)
// is the right neighbour's v seen from the left, v - dFdxFine(v) the left one's seen from the
// right). Reads are what a pass costs on a CPU rasterizer: this is RADIUS + 2 per pair of pixels
// and input.
#include "common/texel.glsl"
#include "blur/weights.glsl"

uniform sampler2D u_ao;
uniform sampler2D u_depth;

layout(location = 0) out vec4 o_pair;  // (AO of 2x, AO of 2x + 1, depth of 2x, depth of 2x + 1)

const int kHalf = RADIUS + 2;  // the texels each fragment of a quad reads

// (AO, depth) at a texel; depth only in bilateral mode.
vec2 read(ivec2 texel) {
#ifdef BILATERAL
  return vec2(texel_at(u_ao, texel).r, texel_at(u_depth, texel).r);
#else
  return vec2(texel_at(u_ao, texel).r, 0.0);
#endif
}

void main() {
  ivec2 pair = ivec2(gl_FragCoord.xy);
  bool left = (pair.x & 1) == 0;
  // Texel p of the quad's window is 2 * (the left fragment's pair) - RADIUS + p.
  int window_start = 2 * (pair.x & ~1) - RADIUS;
  vec2 own[kHalf];
  vec2 neighbours[kHalf];
  for (int k = 0; k < kHalf; ++k) {
    own[k] = read(ivec2(window_start + (left ? k : kHalf + k), pair.y));
    neighbours[k] = own[k] + (left ? 1.0 : -1.0) * dFdxFine(own[k]);
  }
  vec2 window[2 * kHalf];
  for (int p = 0; p < 2 * kHalf; ++p)
    window[p] = left == (p < kHalf) ? own[p % kHalf] : neighbours[p % kHalf];

  // Pixel 2x + c's taps start at window texel c for the left fragment, c + 2 for the right one.
  vec2 result[2];
  for (int c = 0; c < 2; ++c) {
    vec2 taps[kTaps];
    for (int t = 0; t < kTaps; ++t) taps[t] = left ? window[c + t] : window[c + t + 2];
    result[c] = vec2(blurred(taps), taps[RADIUS].y);
  }
  o_pair = vec4(result[0].x, result[1].x, result[0].y, result[1].y);
}
