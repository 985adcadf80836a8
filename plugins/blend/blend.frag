#version 450 core
uniform sampler2D u_ao;
uniform sampler2D u_color;
uniform int u_mode;  // 0 multiply, 1 ao_only

layout(location = 0) out vec4 o_color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float ao = texelFetch(u_ao, pixel, 0).r;
  vec3 color = u_mode == 1 ? vec3(1.0) : texelFetch(u_color, pixel, 0).rgb;
  o_color = vec4(color * ao, 1.0);
}
