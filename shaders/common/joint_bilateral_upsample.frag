#version 450 core
// The host's upsample pass: a reduced-resolution image brought to the frame's resolution
// (common/upsample.glsl). Built with UPSAMPLED.
#include "common/upsample.glsl"

uniform sampler2D u_low_image;

layout(location = 0) out vec4 o_image;

void main() { o_image = upsampled_at_fragment(u_low_image); }
