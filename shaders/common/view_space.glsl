// View-space positions from linear depth. View space is right-handed, the camera looks down -Z,
// and depth textures hold the positive distance along -Z in metres.
uniform mat4 u_projection;

// `pixel` is a position in pixels of a target of `size` pixels (pixel centres at +0.5). Written as
// depth * (pixel * scale + shift): scale and shift depend on uniforms only, so a pass that calls
// this once per tap computes them once and pays a multiply-add and a multiply per tap.
vec3 view_position(vec2 pixel, float depth, vec2 size) {
  vec2 offset = vec2(u_projection[2][0], u_projection[2][1]);  // zero for a symmetric frustum
  vec2 focal = vec2(u_projection[0][0], u_projection[1][1]);
  vec2 scale = 2.0 / (size * focal);
  vec2 shift = (offset - 1.0) / focal;
  return vec3(depth * (pixel * scale + shift), -depth);
}

// The inverse of view_position: where a view-space point lands, in pixels of a `size` target.
vec2 screen_position(vec3 point, vec2 size) {
  vec4 clip = u_projection * vec4(point, 1.0);
  return (clip.xy / clip.w * 0.5 + 0.5) * size;
}
