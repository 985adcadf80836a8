#version 450 core
// Shows one image in the viewer's window, scaled to fill it, in the colours that suit what it
// holds. DISPLAY_MODE (a DisplayMode of core/viewer/output_display.hpp; colour images are blitted)
// is compiled in, one program per mode: llvmpipe runs every branch of a shader for every pixel.
#define kVisibility 1
#define kDepth 2
#define kNormal 3
#define kTwoChannel 4
#define kSignedError 5
#define kDifference 6

uniform sampler2D u_image;
uniform sampler2D u_second;     // error mode: the reference; difference mode: the image subtracted
uniform vec2 u_second_band;     // the guard band of u_second, as u_image_band
uniform int u_channels;         // of u_image (and of u_second in difference mode)
uniform vec2 u_viewport_size;
uniform vec2 u_image_band;      // the fraction of u_image's size on each side that is not shown (guard band)
uniform float u_near;
uniform float u_far;
uniform float u_error_range;    // error and difference modes: the |difference| shown at full colour
layout(location = 0) out vec4 o_color;

const vec3 kSky = vec3(0.18, 0.2, 0.26);

ivec2 texel_of(sampler2D image, vec2 band) {
  vec2 size = vec2(textureSize(image, 0));
  vec2 shown = gl_FragCoord.xy / u_viewport_size * (1.0 - 2.0 * band) + band;
  return ivec2(min(shown * size, size - 1.0));
}

// Blue where the estimate is too dark, red where it is too bright, white where it is right.
vec3 diverging(float error) {
  float t = clamp(error / u_error_range, -1.0, 1.0);
  return t < 0.0 ? mix(vec3(1.0), vec3(0.15, 0.3, 0.9), -t) : mix(vec3(1.0), vec3(0.85, 0.15, 0.1), t);
}

// The grey value of a texel: one channel as it is, colour as the mean of its channels.
float grey(vec4 value) { return u_channels == 1 ? value.r : (value.r + value.g + value.b) / 3.0; }

void main() {
  vec4 value = texelFetch(u_image, texel_of(u_image, u_image_band), 0);
#if DISPLAY_MODE == kVisibility
  vec3 color = value.r < 0.0 ? kSky : vec3(value.r);  // a reference marks sky below 0
#elif DISPLAY_MODE == kDepth
  vec3 color = value.r >= u_far * 0.9999 ? kSky : vec3(1.0 - log(value.r / u_near) / log(u_far / u_near));
#elif DISPLAY_MODE == kNormal
  vec3 color = value.rgb * 0.5 + 0.5;
#elif DISPLAY_MODE == kTwoChannel
  vec3 color = vec3(value.rg, 0.0);
#elif DISPLAY_MODE == kSignedError
  float reference = texelFetch(u_second, texel_of(u_second, u_second_band), 0).r;
  vec3 color = reference < 0.0 ? kSky : diverging(value.r - reference);
#elif DISPLAY_MODE == kDifference
  vec4 second = texelFetch(u_second, texel_of(u_second, u_second_band), 0);
  vec3 color = diverging(grey(value) - grey(second));
#else
#error DISPLAY_MODE names no mode this shader draws
#endif
  o_color = vec4(color, 1.0);
}
