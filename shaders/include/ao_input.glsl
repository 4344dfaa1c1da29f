// The decoded AO input (engine/passes/ao_input.hpp): one RGBA32F texel per
// pixel holding the unit view-space normal (xyz) and the view z (w; negative
// in front of the camera, 0 for sky). The AO estimators and the blur read
// one texel per sample instead of a depth and an octahedral normal, and turn
// view positions into screen positions with the projection's sparse form:
//
//   screen = aoScreenScale · xy / −z + aoScreenOffset      (pixels, y up)
//   xy     = −z · (screen − aoScreenOffset) / aoScreenScale
//
// with aoScreenScale = size/2 · (P[0][0], P[1][1]) and aoScreenOffset =
// size/2 · (1 − (P[2][0], P[2][1])) for scene::reversedZInfinitePerspective
// (clip = (sx·x + ox·z, sy·y + oy·z, near, −z)). Uniforms from
// passes::setAoInputUniforms.
#ifndef FOVEA_AO_INPUT_GLSL
#define FOVEA_AO_INPUT_GLSL

uniform vec2 aoScreenScale;
uniform vec2 aoScreenOffset;
uniform vec2 aoInverseScreenScale;  // 1 / aoScreenScale

// NaN z counts as sky too.
bool isSkyTexel(vec4 texel) { return !(texel.w < 0.0); }

// The view position of `pixel`'s centre at view z `z`.
vec3 aoViewPosition(ivec2 pixel, float z) {
  return vec3(-z * ((vec2(pixel) + 0.5 - aoScreenOffset) * aoInverseScreenScale), z);
}

// Where a view-space point in front of the camera (z < 0) lands, in pixels.
vec2 aoScreenPosition(vec3 p) { return aoScreenScale * p.xy / -p.z + aoScreenOffset; }

#endif  // FOVEA_AO_INPUT_GLSL
