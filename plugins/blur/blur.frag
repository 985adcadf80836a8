#version 450 core
// One direction of a separable Gaussian (VERTICAL selects y); in bilateral mode (BILATERAL defined)
// taps across a depth edge lose weight, so occlusion does not bleed between foreground and
// background. RADIUS and SIGMA are compiled in: the loop unrolls and the Gaussian weights become
// constants.
//
// The two fragments of a 2x2 quad that are neighbours along the direction need 2 RADIUS + 2
// texels between them, so each reads every other one (offsets -RADIUS, -RADIUS + 2, ... RADIUS)
// and takes its neighbour's reads through the fine derivative: v + dFdxFine(v) is the right
// neighbour's v seen from the left, v - dFdxFine(v) the left one's seen from the right. Half the
// texel reads of a plain loop; reads are what a pass costs on a CPU rasterizer.
//
// The mean is taken of occlusion (1 - AO), so where every tap is unoccluded (sky, open floor) the
// sum is exactly 0 and the output exactly 1, whatever the rounding of the weights.
//
// The horizontal pass reads the AO and the depth and writes (blurred AO, depth) (KEYED off); the
// vertical pass reads that one texture (KEYED), so each of its taps is one read. Reads go through
// texel_at, whose edge clamp is the sampler's.
#include "common/texel.glsl"

uniform sampler2D u_ao;
uniform sampler2D u_depth;
uniform float u_depth_tolerance;

#ifdef VERTICAL
const ivec2 kDirection = ivec2(0, 1);
#define NEIGHBOUR_DELTA dFdyFine
#define ALONG(v) v.y
#else
const ivec2 kDirection = ivec2(1, 0);
#define NEIGHBOUR_DELTA dFdxFine
#define ALONG(v) v.x
#endif

const float kInverseTwoSigmaSquared = 1.0 / (2.0 * SIGMA * SIGMA);

#ifdef KEYED
layout(location = 0) out float o_ao;
#else
layout(location = 0) out vec2 o_ao_depth;
#endif

// (AO, depth) at a texel; depth only in bilateral mode.
vec2 read(ivec2 texel) {
#ifdef KEYED
  return texel_at(u_ao, texel).rg;
#elif defined(BILATERAL)
  return vec2(texel_at(u_ao, texel).r, texel_at(u_depth, texel).r);
#else
  return vec2(texel_at(u_ao, texel).r, 0.0);
#endif
}

float gaussian(int offset) { return abs(offset) <= RADIUS ? exp(-float(offset * offset) * kInverseTwoSigmaSquared) : 0.0; }

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec2 own[RADIUS + 1];
  for (int k = 0; k <= RADIUS; ++k) own[k] = read(pixel + (2 * k - RADIUS) * kDirection);
  // With an even radius the pixel itself is one of its own reads.
  float center_depth = RADIUS % 2 == 0 ? own[RADIUS / 2].y : read(pixel).y;
#ifdef BILATERAL
  float inverse_tolerance = 1.0 / (u_depth_tolerance * center_depth);
#endif
  // +1 for the first fragment of its quad along the direction (its neighbour is ahead), -1 for the second.
  int side = (ALONG(pixel) & 1) == 0 ? 1 : -1;

  float sum = 0.0;
  float weight_sum = 0.0;
  for (int k = 0; k <= RADIUS; ++k) {
    int offset = 2 * k - RADIUS;
    vec2 neighbour = own[k] + float(side) * NEIGHBOUR_DELTA(own[k]);
    vec2 weight = vec2(gaussian(offset), side > 0 ? gaussian(offset + 1) : gaussian(offset - 1));
#ifdef BILATERAL
    vec2 relative = (vec2(own[k].y, neighbour.y) - center_depth) * inverse_tolerance;
    weight *= max(vec2(0.0), 1.0 - relative * relative);
#endif
    sum += dot(weight, 1.0 - vec2(own[k].x, neighbour.x));
    weight_sum += weight.x + weight.y;
  }
#ifdef KEYED
  o_ao = 1.0 - sum / weight_sum;
#else
  o_ao_depth = vec2(1.0 - sum / weight_sum, center_depth);
#endif
}
