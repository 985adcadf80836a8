// The half-resolution level of a depth image, level 1 of SAO's depth pyramid made straight from the
// depth by common/depth_downsample.frag (texel t holds full-resolution texel 2 t + (t.y & 1, t.x & 1)),
// for a pass that chooses once per pixel to read all its taps there: a disk that is wide in pixels
// then touches a quarter of the texels, so its taps stay in the caches at large output sizes.
// Reads through common/texel.glsl's texel_at, which the including shader provides.
uniform sampler2D u_half_depth;

// The depth under the full-resolution texel `tap`, and the full-resolution texel it was taken from.
// A half level's size is rounded down, so an odd image's last row and column read its last texel.
float half_depth(ivec2 tap, out ivec2 source) {
  ivec2 texel = min(tap >> 1, textureSize(u_half_depth, 0) - 1);
  source = (texel << 1) + (texel.yx & 1);
  return texel_at(u_half_depth, texel).r;
}
