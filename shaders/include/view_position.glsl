// View-space positions from reversed-Z depth with an infinite far plane
// (scene::reversedZInfinitePerspective: clip = (sx·x + ox·z, sy·y + oy·z, near, −z)).
// The matrix is inverted in closed form, z = −near/depth, which keeps full
// relative precision as depth → 0 (far away), where multiplying by the
// inverse matrix would divide by a vanishing w. The C++ twin (double) is
// engine/ao/view_position.cpp. The matrix is assumed to have been
// checked on the CPU (reference::reversedZProjection).
#ifndef FOVEA_VIEW_POSITION_GLSL
#define FOVEA_VIEW_POSITION_GLSL

// Depth 0 is the clear value (sky); NaN and denormal-small depths count as sky
// too, so near/depth never overflows.
bool isSkyDepth(float depth) { return !(depth > 1e-30); }

// Negative in front of the camera. Depths above 1 (closer than the near
// plane: never rasterised, only corrupt input) count as 1.
float viewZFromDepth(float depth, mat4 projection) {
  return -projection[3][2] / min(depth, 1.0);
}

// The view position on the eye ray through `ndc` at view z `z`, from the
// projection's sparse terms: scale = (P[0][0], P[1][1]), offset = (P[2][0],
// P[2][1]). (ao_input.glsl's aoViewPosition is the same ray in pixels, with a
// multiplication by the inverse scale in place of this division: cheaper per
// sample, but not equal to the bit, so each pass keeps the form its CPU twin
// and its tests were written against.)
vec3 viewPositionFromNdc(vec2 ndc, float z, vec2 scale, vec2 offset) {
  return vec3(-z * (ndc + offset) / scale, z);
}

// `pixel`'s centre in NDC, for an image of `size` pixels. `pixel` is the
// integer pixel index (gl_FragCoord.xy rounded down, y from the bottom).
vec2 pixelCentreNdc(ivec2 pixel, vec2 size) { return (vec2(pixel) + 0.5) / size * 2.0 - 1.0; }

// The view position on the eye ray through `pixel`'s centre at view z `z`.
vec3 viewPositionFromViewZ(ivec2 pixel, vec2 size, float z, mat4 projection) {
  return viewPositionFromNdc(pixelCentreNdc(pixel, size), z,
                             vec2(projection[0][0], projection[1][1]),
                             vec2(projection[2][0], projection[2][1]));
}

vec3 viewPositionFromDepth(ivec2 pixel, vec2 size, float depth, mat4 projection) {
  return viewPositionFromViewZ(pixel, size, viewZFromDepth(depth, projection), projection);
}

#endif  // FOVEA_VIEW_POSITION_GLSL
