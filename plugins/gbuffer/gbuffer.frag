#version 450 core
// Writes only the attachments the pipeline reads: each output is compiled in by its define.
in vec3 v_view_position;
in vec3 v_view_normal;

uniform mat4 u_view;
uniform vec3 u_albedo;

#ifdef WRITE_DEPTH
layout(location = 0) out float o_depth;
#endif
#ifdef WRITE_NORMAL
layout(location = 1) out vec4 o_normal;
#endif
#ifdef WRITE_ALBEDO
layout(location = 2) out vec4 o_albedo;
#endif
#ifdef WRITE_COLOR
layout(location = 3) out vec4 o_color;
#endif

#include "gbuffer/facing_normal.glsl"

vec3 view_normal() { return facing_normal(v_view_position, v_view_normal); }

void main() {
#ifdef WRITE_DEPTH
  o_depth = -v_view_position.z;
#endif
#ifdef WRITE_NORMAL
  o_normal = vec4(view_normal(), 0.0);
#endif
#ifdef WRITE_ALBEDO
  o_albedo = vec4(u_albedo, 1.0);
#endif
#ifdef WRITE_COLOR
  // A simply lit scene for AO to darken: a sky term that AO modulates plus one soft key light.
  vec3 light = normalize(mat3(u_view) * vec3(0.4, 1.0, 0.3));
  float lighting = 0.6 + 0.4 * max(dot(view_normal(), light), 0.0);
  o_color = vec4(u_albedo * lighting, 1.0);
#endif
}
