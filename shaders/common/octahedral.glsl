// A unit vector in two numbers (Cigolle et al. 2014, "A survey of efficient representations for
// independent unit vectors"): projected onto the octahedron |x| + |y| + |z| = 1, whose lower half
// folds out over the corners of the square [-1, 1]^2. Stored in half floats, a normal keeps about
// the precision of its three half-float components. The zero vector (no surface) encodes as +z.
vec2 octahedral_sign(vec2 p) { return vec2(p.x >= 0.0 ? 1.0 : -1.0, p.y >= 0.0 ? 1.0 : -1.0); }

vec2 octahedral_encode(vec3 v) {
  vec2 p = v.xy / max(abs(v.x) + abs(v.y) + abs(v.z), 1e-30);
  return v.z < 0.0 ? (1.0 - abs(p.yx)) * octahedral_sign(p) : p;
}

vec3 octahedral_decode(vec2 p) {
  vec3 v = vec3(p, 1.0 - abs(p.x) - abs(p.y));
  if (v.z < 0.0) v.xy = (1.0 - abs(v.yx)) * octahedral_sign(v.xy);
  return normalize(v);
}
