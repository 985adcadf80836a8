#version 450 core
#include "common/foveation.glsl"
layout(location = 0) out float o_count;
void main() { o_count = float(foveated_count(TAPS)); }
