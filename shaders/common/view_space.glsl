// View-space positions from linear depth. View space is right-handed, the camera looks down -Z,
// and depth textures hold the positive distance along -Z in metres.
uniform mat4 u_projection;

// A pixel p's view ray through a target of `size` pixels is (p * xy + zw, -1): xy and zw depend
// on uniforms only. Without loop-invariant code motion in the shader compiler, a loop computes
// them once only if it is handed them.
vec4 pixel_ray(vec2 size) {
  vec2 offset = vec2(u_projection[2][0], u_projection[2][1]);  // zero for a symmetric frustum
  vec2 focal = vec2(u_projection[0][0], u_projection[1][1]);
  return vec4(2.0 / (size * focal), (offset - 1.0) / focal);
}

// `pixel` is a position in pixels (pixel centres at +0.5), `ray` its target's pixel_ray: a multiply-add
// and a multiply.
vec3 view_position(vec2 pixel, float depth, vec4 ray) { return vec3(depth * (pixel * ray.xy + ray.zw), -depth); }

// The same for a target of `size` pixels.
vec3 view_position(vec2 pixel, float depth, vec2 size) { return view_position(pixel, depth, pixel_ray(size)); }

// The inverse of view_position: where a view-space point lands, in pixels of a `size` target.
vec2 screen_position(vec3 point, vec2 size) {
  vec4 clip = u_projection * vec4(point, 1.0);
  return (clip.xy / clip.w * 0.5 + 0.5) * size;
}
