// One texel of a pass's input or pooled target by integer coordinates. The host's textures are
// sampled with nearest filtering and clamp-to-edge wrapping, so a sample at the texel's centre is
// that texel, and a texel beyond the border reads the nearest edge texel: texel_at(image, t) is
// texelFetch(image, clamp(t, ivec2(0), size - 1), 0). On llvmpipe it costs about half as much as
// texelFetch (docs/results.md, "Frame cost on llvmpipe"); in a loop that reads one image,
// textureSize and the reciprocal are computed once.
vec4 texel_at(sampler2D image, ivec2 texel) {
  return textureLod(image, (vec2(texel) + 0.5) / vec2(textureSize(image, 0)), 0.0);
}

// The same for a packed integer image (e.g. rgba32ui).
uvec4 texel_at(usampler2D image, ivec2 texel) {
  return textureLod(image, (vec2(texel) + 0.5) / vec2(textureSize(image, 0)), 0.0);
}

// The texel whose centre is `center` (x.5 values, in pixels): texel_at(image, ivec2(center)).
vec4 texel_at_center(sampler2D image, vec2 center) {
  return textureLod(image, center / vec2(textureSize(image, 0)), 0.0);
}

// The texel under a fragment of a target of the image's size: texel_at(image, ivec2(gl_FragCoord.xy)).
vec4 texel_at_fragment(sampler2D image) { return texel_at_center(image, gl_FragCoord.xy); }
