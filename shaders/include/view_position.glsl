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

// The view position on the eye ray through `pixel`'s centre at view z `z`.
// `pixel` is the integer pixel index (gl_FragCoord.xy rounded down, y from the bottom).
vec3 viewPositionFromViewZ(ivec2 pixel, vec2 size, float z, mat4 projection) {
  vec2 ndc = (vec2(pixel) + 0.5) / size * 2.0 - 1.0;
  vec2 xy = -z * (ndc + vec2(projection[2][0], projection[2][1])) /
            vec2(projection[0][0], projection[1][1]);
  return vec3(xy, z);
}

vec3 viewPositionFromDepth(ivec2 pixel, vec2 size, float depth, mat4 projection) {
  return viewPositionFromViewZ(pixel, size, viewZFromDepth(depth, projection), projection);
}

#endif  // FOVEA_VIEW_POSITION_GLSL
