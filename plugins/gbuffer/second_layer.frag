#version 450 core
// The second depth layer by depth peeling (Mara et al. 2016): of the fragments more than
// u_separation behind the first layer's surface at their pixel, the depth test keeps the
// nearest. Nearer ones are discarded, so a thin object's own back faces within the separation are
// skipped and what stands behind it shows. Where nothing does, the clear (the far plane) stays.
#include "common/texel.glsl"
#include "gbuffer/facing_normal.glsl"

in vec3 v_view_position;
in vec3 v_view_normal;

uniform sampler2D u_first_depth;
uniform float u_separation;

layout(location = 0) out float o_depth2;
#ifdef WRITE_NORMAL2
layout(location = 1) out vec4 o_normal2;
#endif

void main() {
  float depth = -v_view_position.z;
  if (depth <= texel_at_fragment(u_first_depth).r + u_separation) discard;
  o_depth2 = depth;
#ifdef WRITE_NORMAL2
  o_normal2 = vec4(facing_normal(v_view_position, v_view_normal), 0.0);
#endif
}
