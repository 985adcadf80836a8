// Where the fragment being shaded falls in an input of another size: a wrapper (MSSAO) runs a base
// technique with output and inputs of different sizes, so a pass works in its inputs' pixels.
uniform vec2 u_target_size;
uniform float u_proj_scale;

ivec2 input_texel(sampler2D input_image) {
  ivec2 size = textureSize(input_image, 0);
  return clamp(ivec2(gl_FragCoord.xy / u_target_size * vec2(size)), ivec2(0), size - 1);
}

// A world-space length at linear depth `depth`, in pixels of an input `input_size` pixels large
// (u_proj_scale is per target pixel).
float pixels_in_input(float length_m, float depth, vec2 input_size) {
  return u_proj_scale * length_m / depth * (input_size.y / u_target_size.y);
}
