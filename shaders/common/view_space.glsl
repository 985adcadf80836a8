// View-space positions from linear depth. View space is right-handed, the camera looks down -Z,
// and depth textures hold the positive distance along -Z in metres.
uniform mat4 u_projection;

// A pixel p's view ray through a target of `size` pixels is (p * scale + shift, -1): both depend on
// uniforms only. The shader compiler decides whether to unroll a loop by the size of its body
// before anything is moved out of it, so a loop whose taps need them is handed them.
vec2 pixel_ray_scale(vec2 size) { return 2.0 / (size * vec2(u_projection[0][0], u_projection[1][1])); }
vec2 pixel_ray_shift() {
  vec2 offset = vec2(u_projection[2][0], u_projection[2][1]);  // zero for a symmetric frustum
  return (offset - 1.0) / vec2(u_projection[0][0], u_projection[1][1]);
}

// `pixel` is a position in pixels (pixel centres at +0.5): a multiply-add and a multiply.
vec3 view_position(vec2 pixel, float depth, vec2 scale, vec2 shift) {
  return vec3(depth * (pixel * scale + shift), -depth);
}

// The same for a target of `size` pixels.
vec3 view_position(vec2 pixel, float depth, vec2 size) {
  return view_position(pixel, depth, pixel_ray_scale(size), pixel_ray_shift());
}

// The inverse of view_position: where a view-space point lands, in pixels of a `size` target.
vec2 screen_position(vec3 point, vec2 size) {
  vec4 clip = u_projection * vec4(point, 1.0);
  return (clip.xy / clip.w * 0.5 + 0.5) * size;
}
