// The joint bilateral upsample: a reduced-resolution image at a full-resolution pixel from the four
// nearest reduced texels, each weighed by its bilinear weight times how alike its geometry is to
// the pixel's (relative depth difference within kDepthTolerance and, with UPSAMPLE_NORMALS, how
// much the normals face the same way), so an occluded foreground never bleeds onto the background
// behind it (the halo of a plain bilinear upsample). Where no reduced texel resembles the pixel (a
// feature thinner than a reduced texel), it takes the texel nearest in depth.
//
// The host's upsample pass (common/joint_bilateral_upsample.frag) runs it; a pass at full
// resolution whose input declares `upsampled_on_read` reads that input through
// full_resolution_at_fragment, and where the host binds a reduced image to it, it builds the pass
// with UPSAMPLED and the upsample runs inside the pass instead of as a pass of its own. It binds
// the frame's depth (and normal), and the reduced geometry: keys (common/geometry_key.glsl) with
// normals, else the reduced depth. UPSAMPLE_ONE_CHANNEL: the image has one channel, read in a gather.
#include "common/texel.glsl"

#ifdef UPSAMPLED
#include "common/geometry_key.glsl"

uniform sampler2D u_upsample_depth;
#ifdef UPSAMPLE_NORMALS
uniform sampler2D u_upsample_normal;
uniform usampler2D u_upsample_key;
#else
uniform sampler2D u_upsample_low_depth;
#endif

const float kDepthTolerance = 0.1;

// The four reduced texels around the pixel come in gathers, in the gather's order: (0, 1) (1, 1)
// (1, 0) (0, 0) from the footprint's lower left.
const ivec2 kCorners[4] = ivec2[4](ivec2(0, 1), ivec2(1, 1), ivec2(1, 0), ivec2(0, 0));

// The corner nearest in depth; the first of equals.
int nearest_corner(vec4 differences) {
  int nearest = 0;
  for (int i = 1; i < 4; ++i)
    if (differences[i] < differences[nearest]) nearest = i;
  return nearest;
}

vec4 upsampled_at_fragment(sampler2D low_image) {
  float depth = texel_at_fragment(u_upsample_depth).r;
  vec2 low_size = vec2(textureSize(low_image, 0));
  vec2 position = gl_FragCoord.xy * low_size / vec2(textureSize(u_upsample_depth, 0)) - 0.5;
  ivec2 base = ivec2(floor(position));
  vec2 f = position - vec2(base);
  vec2 footprint = vec2(base + 1) / low_size;
#ifdef UPSAMPLE_NORMALS
  uvec4 keys = textureGather(u_upsample_key, footprint);
  vec4 low_depths = vec4(key_depth(keys.x), key_depth(keys.y), key_depth(keys.z), key_depth(keys.w));
#else
  vec4 low_depths = textureGather(u_upsample_low_depth, footprint);
#endif
  vec4 bilinear = vec4(1.0 - f.x, f.x, f.x, 1.0 - f.x) * vec4(f.y, f.y, 1.0 - f.y, 1.0 - f.y);
  vec4 differences = abs(low_depths - depth);
  vec4 relative = differences / (kDepthTolerance * depth);
  vec4 weights = bilinear * max(vec4(0.0), 1.0 - relative * relative);
#ifdef UPSAMPLE_NORMALS
  vec3 normal = texel_at_fragment(u_upsample_normal).xyz;
  vec4 facing = max(vec4(0.0), vec4(dot(normal, key_normal(keys.x)), dot(normal, key_normal(keys.y)),
                                    dot(normal, key_normal(keys.z)), dot(normal, key_normal(keys.w))));
  facing *= facing;
  weights *= facing * facing;
#endif
#ifdef UPSAMPLE_ONE_CHANNEL
  vec4 low_values = textureGather(low_image, footprint);
  float weight_sum = dot(weights, vec4(1.0));
  if (weight_sum > 1e-4) return vec4(dot(weights, low_values) / weight_sum);
  return vec4(low_values[nearest_corner(differences)]);
#else
  vec4 sum = vec4(0.0);
  for (int i = 0; i < 4; ++i) sum += weights[i] * texel_at(low_image, base + kCorners[i]);
  float weight_sum = dot(weights, vec4(1.0));
  if (weight_sum > 1e-4) return sum / weight_sum;
  return texel_at(low_image, base + kCorners[nearest_corner(differences)]);
#endif
}

vec4 full_resolution_at_fragment(sampler2D image) { return upsampled_at_fragment(image); }
#else
vec4 full_resolution_at_fragment(sampler2D image) { return texel_at_fragment(image); }
#endif
