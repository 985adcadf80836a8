#version 450 core
// The vertical pass of the separable blur (blur/weights.glsl has the filter), from the horizontal
// pass's target: component c of texel (x, y) holds pixel 4x + c of row y (blur/packing.glsl), so
// a tap is one read. The two fragments of a 2x2 quad that are vertical neighbours need
// 2 RADIUS + 2 texels between them, so each reads every other one (offsets -RADIUS, -RADIUS + 2,
// ... RADIUS) and takes its neighbour's reads through dFdyFine, as the horizontal pass does.
#include "common/texel.glsl"
#include "blur/packing.glsl"
#include "blur/weights.glsl"

uniform usampler2D u_columns;  // the horizontal pass's target

layout(location = 0) out float o_ao;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  int column = pixel.x & 3;
  // +1 for the upper fragment of its quad (its neighbour is at y + 1), -1 for the lower one.
  int side = (pixel.y & 1) == 0 ? 1 : -1;
  vec2 own[RADIUS + 1];
  vec2 neighbours[RADIUS + 1];
  for (int k = 0; k <= RADIUS; ++k) {
    own[k] = unpacked_tap(texel_at(u_columns, ivec2(pixel.x >> 2, pixel.y + 2 * k - RADIUS))[column]);
    neighbours[k] = own[k] + float(side) * dFdyFine(own[k]);
  }
  // Offset o = 2 k - RADIUS is own[k]; the neighbour's own[k] is at offset o + side.
  vec2 taps[kTaps];
  for (int t = 0; t < kTaps; ++t) {
    int k = t / 2;
    taps[t] = t % 2 == 0 ? own[k] : (side > 0 ? neighbours[k] : neighbours[k + 1]);
  }
  o_ao = 1.0 - blurred_occlusion(taps);
}
