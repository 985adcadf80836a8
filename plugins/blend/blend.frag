#version 450 core
// The AO image may come from a pass at a reduced scale: full_resolution_at_fragment then upsamples
// it here (common/upsample.glsl), which saves the host a full-resolution pass of its own.
#include "common/upsample.glsl"

uniform sampler2D u_ao;
uniform sampler2D u_color;
uniform int u_mode;  // 0 multiply, 1 ao_only

layout(location = 0) out vec4 o_color;

void main() {
  float ao = full_resolution_at_fragment(u_ao).r;
  vec3 color = u_mode == 1 ? vec3(1.0) : texel_at_fragment(u_color).rgb;
  o_color = vec4(color * ao, 1.0);
}
