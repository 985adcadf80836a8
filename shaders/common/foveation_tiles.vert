#version 450 core
// A foveated pass's tiles (core/pipeline/foveation_tiles.hpp): a point at each centre, in normalised device coordinates.
layout(location = 0) in vec2 a_center;
void main() { gl_Position = vec4(a_center, 0.0, 1.0); }
