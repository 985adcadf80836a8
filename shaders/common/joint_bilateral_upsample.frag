#version 450 core
// A reduced-resolution image brought to full resolution by a joint bilateral filter: each pixel
// weighs the four nearest reduced texels by their bilinear weight times how alike their geometry
// is to its own (relative depth difference within kDepthTolerance, and with normals, how much they
// face the same way), so an occluded foreground never bleeds onto the background behind it (the
// halo of a plain bilinear upsample). Where no reduced texel resembles the pixel (a feature thinner
// than a reduced texel), it takes the texel nearest in depth.
#include "common/texel.glsl"

uniform sampler2D u_low_image;
uniform sampler2D u_low_depth;
uniform sampler2D u_full_depth;
#ifdef WITH_NORMALS
uniform sampler2D u_low_normal;
uniform sampler2D u_full_normal;
#endif

layout(location = 0) out vec4 o_image;

const float kDepthTolerance = 0.1;

// The four reduced texels around the pixel come in gathers, in the gather's order: (0, 1) (1, 1)
// (1, 0) (0, 0) from the footprint's lower left; a one-channel image (ONE_CHANNEL) in one gather too.
const ivec2 kCorners[4] = ivec2[4](ivec2(0, 1), ivec2(1, 1), ivec2(1, 0), ivec2(0, 0));

void main() {
  float depth = texel_at_fragment(u_full_depth).r;
#ifdef WITH_NORMALS
  vec3 normal = texel_at_fragment(u_full_normal).xyz;
#endif
  vec2 low_size = vec2(textureSize(u_low_image, 0));
  vec2 position = gl_FragCoord.xy * low_size / vec2(textureSize(u_full_depth, 0)) - 0.5;
  ivec2 base = ivec2(floor(position));
  vec2 f = position - vec2(base);
  vec2 footprint = vec2(base + 1) / low_size;
  vec4 low_depths = textureGather(u_low_depth, footprint);
#ifdef ONE_CHANNEL
  vec4 low_values = textureGather(u_low_image, footprint);
#endif
  float inverse_tolerance = 1.0 / (kDepthTolerance * depth);
  vec4 sum = vec4(0.0), nearest = vec4(0.0);
  float weight_sum = 0.0, nearest_difference = 1e30;
  for (int i = 0; i < 4; ++i) {
    ivec2 corner = kCorners[i];
    float bilinear = (corner.x == 1 ? f.x : 1.0 - f.x) * (corner.y == 1 ? f.y : 1.0 - f.y);
    float difference = abs(low_depths[i] - depth);
    float relative = difference * inverse_tolerance;
    float weight = bilinear * max(0.0, 1.0 - relative * relative);
#ifdef WITH_NORMALS
    float facing = max(0.0, dot(normal, texel_at(u_low_normal, base + corner).xyz));
    facing *= facing;
    weight *= facing * facing;
#endif
#ifdef ONE_CHANNEL
    vec4 value = vec4(low_values[i]);
#else
    vec4 value = texel_at(u_low_image, base + corner);
#endif
    sum += weight * value;
    weight_sum += weight;
    if (difference < nearest_difference) {
      nearest_difference = difference;
      nearest = value;
    }
  }
  o_image = weight_sum > 1e-4 ? sum / weight_sum : nearest;
}
