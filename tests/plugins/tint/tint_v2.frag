#version 450 core
uniform float u_strength;
uniform float u_offset;
layout(location = 0) out float o_ao;
void main() { o_ao = u_strength + u_offset; }
