// The interpolated normal turned toward the camera, so two-sided surfaces shade alike from both sides.
vec3 facing_normal(vec3 view_position, vec3 view_normal) {
  vec3 normal = normalize(view_normal);
  return dot(normal, view_position) > 0.0 ? -normal : normal;
}
