#version 450 core
uniform sampler2D u_depth;
layout(location = 0) out float o_ao;
void main() { o_ao = exp(-texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r / 10.0); }
