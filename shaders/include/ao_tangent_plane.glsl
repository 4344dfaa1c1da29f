// Where the eye ray through a sample meets the stored surface under it, for
// the AO estimators (ssao.frag, gtao.frag): the texel's tangent plane, not
// the texel centre's depth. At grazing angles a texel spans metres of depth,
// and its centre would self-occlude a flat floor; samples of a plane lie on
// the plane, whatever texel they snap to. The CPU twins (double) are
// engine/reference/ssao_reference.cpp and gtao_reference.cpp.
#ifndef FOVEA_AO_TANGENT_PLANE_GLSL
#define FOVEA_AO_TANGENT_PLANE_GLSL

#include "ao_input.glsl"

// `ray`: any point of the eye ray but the eye (view space); `texel` and
// `scene`: the pixel the ray's sample snapped to and its AO input texel.
// True where the ray meets the texel's tangent plane in front of the eye, at
// along · ray; false where the plane lies behind the eye or the ray runs
// (almost) along it, and the caller falls back to the texel's view z.
bool aoTangentPlaneHit(vec3 ray, ivec2 texel, vec4 scene, out float along) {
  float facing = dot(ray, scene.xyz);
  along = dot(aoViewPosition(texel, scene.w), scene.xyz) / facing;
  return abs(facing) > 1e-6 * length(ray) && along > 0.0;
}

#endif  // FOVEA_AO_TANGENT_PLANE_GLSL
