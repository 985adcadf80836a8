#version 450 core
// The horizontal pass of the separable blur (blur/weights.glsl has the filter). A fragment of a
// target a quarter as wide as the image blurs the four pixels 4x ... 4x + 3 and writes each one's
// (blurred occlusion, depth) packed into one 32-bit component (blur/packing.glsl), so that a tap
// of the vertical pass is one read.
//
// The two fragments of a 2x2 quad that are horizontal neighbours cover eight pixels, whose taps
// span 2 RADIUS + 8 texels of a row: each fragment reads half of them, the left one the first
// half, and takes the other half from its neighbour through the fine derivative (v + dFdxFine(v)
// is the right neighbour's v seen from the left, v - dFdxFine(v) the left one's seen from the
// right). Reads are what a pass costs on a CPU rasterizer: this is RADIUS / 4 + 1 per pixel and
// input.
#include "common/texel.glsl"
#include "blur/packing.glsl"
#include "blur/weights.glsl"

uniform sampler2D u_ao;
uniform sampler2D u_depth;

layout(location = 0) out uvec4 o_columns;  // packed_tap of pixels 4x ... 4x + 3

const int kColumns = 4;               // pixels per fragment
const int kHalf = RADIUS + kColumns;  // the texels each fragment of a quad reads

// (occlusion, depth) at a texel; depth only in bilateral mode.
vec2 read(ivec2 texel) {
#ifdef BILATERAL
  return vec2(1.0 - texel_at(u_ao, texel).r, texel_at(u_depth, texel).r);
#else
  return vec2(1.0 - texel_at(u_ao, texel).r, 0.0);
#endif
}

void main() {
  ivec2 group = ivec2(gl_FragCoord.xy);
  bool left = (group.x & 1) == 0;
  // Texel p of the quad's window is kColumns * (the left fragment's group) - RADIUS + p.
  int window_start = kColumns * (group.x & ~1) - RADIUS;
  vec2 own[kHalf];
  vec2 neighbours[kHalf];
  for (int k = 0; k < kHalf; ++k) {
    own[k] = read(ivec2(window_start + (left ? k : kHalf + k), group.y));
    neighbours[k] = own[k] + (left ? 1.0 : -1.0) * dFdxFine(own[k]);
  }
  vec2 window[2 * kHalf];
  for (int p = 0; p < 2 * kHalf; ++p)
    window[p] = left == (p < kHalf) ? own[p % kHalf] : neighbours[p % kHalf];

  // Pixel kColumns x + c's taps start at window texel c for the left fragment, c + kColumns for
  // the right one.
  for (int c = 0; c < kColumns; ++c) {
    vec2 taps[kTaps];
    for (int t = 0; t < kTaps; ++t) taps[t] = left ? window[c + t] : window[c + t + kColumns];
    o_columns[c] = packed_tap(vec2(blurred_occlusion(taps), taps[RADIUS].y));
  }
}
