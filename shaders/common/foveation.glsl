// Foveated tap counts (docs/foveation.md): a pass with a `foveation:` option runs fewer taps away
// from where the viewer looks. A pixel's eccentricity e is the angle between its view ray and the
// ray through the centre; the share of the taps kept is 1 up to the inner angle, min_fraction from
// the outer angle on, and between them its reciprocal, the taps' spacing, grows linearly in e (as
// the eye's minimum angle of resolution does). A pixel runs ceil(share * full) of `full` taps (less
// 0.001, so float rounding never adds one), at least one.
// A technique opts in in its tap loop, `int samples = foveated_count(SAMPLES);`, and takes its
// pattern and normalisation over `samples`. The host builds a foveated pass's programs with
// FOVEATED and sets the uniforms on every draw; any other program keeps the constant count.
#ifdef FOVEATED
uniform vec4 u_fovea_pixel_ray;  // a target pixel p's view ray is (p * xy + zw, -1)
uniform vec3 u_fovea_direction;  // the unit view ray through the centre
uniform vec3 u_foveation;        // inner and outer eccentricity (radians), min_fraction

float foveated_share(vec2 pixel) {
  vec3 ray = normalize(vec3(pixel * u_fovea_pixel_ray.xy + u_fovea_pixel_ray.zw, -1.0));
  float eccentricity = acos(clamp(dot(ray, u_fovea_direction), -1.0, 1.0));
  float outward = clamp((eccentricity - u_foveation.x) / (u_foveation.y - u_foveation.x), 0.0, 1.0);
  return 1.0 / (1.0 + outward * (1.0 / u_foveation.z - 1.0));
}

// How many of `full` taps this fragment runs.
int foveated_count(int full) { return max(1, int(ceil(float(full) * foveated_share(gl_FragCoord.xy) - 1e-3))); }
#else
#define foveated_count(full) (full)
#endif
