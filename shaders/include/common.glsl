// Small helpers shared by every shader. Include with #include "common.glsl";
// the guard makes a second include harmless even without fovea's
// include-once rule (e.g. when pasted into another tool).
#ifndef FOVEA_COMMON_GLSL
#define FOVEA_COMMON_GLSL

#include "constants.glsl"

float saturate(float x) { return clamp(x, 0.0, 1.0); }
vec3 saturate(vec3 x) { return clamp(x, vec3(0.0), vec3(1.0)); }

// The sRGB transfer function (IEC 61966-2-1), per channel: linear below the
// knee, a 2.4 power above it. Inputs are clamped to [0, 1].
vec3 linearToSrgb(vec3 linear) {
  vec3 c = saturate(linear);
  vec3 low = c * 12.92;
  vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

vec3 srgbToLinear(vec3 srgb) {
  vec3 c = saturate(srgb);
  vec3 low = c / 12.92;
  vec3 high = pow((c + 0.055) / 1.055, vec3(2.4));
  return mix(high, low, lessThanEqual(c, vec3(0.04045)));
}

// GL counts rows from the bottom (gl_FragCoord, texelFetch, images); the CPU
// side, the sample budget, the rate tiles, the gaze and the labels count them
// from the top (docs/ARCHITECTURE.md, coordinates). The flip between the two
// is its own inverse. `pixel`: an integer pixel of an image `heightPx` rows
// high, either way round.
ivec2 topLeftPixel(ivec2 pixel, int heightPx) { return ivec2(pixel.x, heightPx - 1 - pixel.y); }

// The top-left pixel of the fragment, from gl_FragCoord.
ivec2 topLeftPixel(vec4 fragCoord, float heightPx) {
  return topLeftPixel(ivec2(fragCoord.xy), int(heightPx));
}

#endif  // FOVEA_COMMON_GLSL
