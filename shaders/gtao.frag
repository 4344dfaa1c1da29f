// Horizon-based AO in the GTAO family (Jimenez et al. 2016): slices through
// the view direction, a horizon search on both sides of each slice, and the
// cosine-weighted visibility between the horizons in closed form against the
// normal projected into the slice. docs/ssao.md "Horizon-based AO" is the
// specification, step by step; the CPU twin in double precision is
// engine/reference/gtao_reference.cpp.
//
// One program for full-frame and gaze-dependent AO: the per-pixel budget N
// comes from the frame's sample budget (foveation.glsl, uniform in full
// mode) and becomes slices × steps (gtao_work.glsl).
//
// With AO_RATE defined (1, 2 or 4), as ssao.frag: the output is that rate's
// grid (ao_rate_tiles.glsl), drawn over runs of tiles; each fragment is the
// AO of the render pixel it stands for, with the noise indexed by the
// sample's own position, so the blur's 4 × 4 window on the grid still holds
// all 16 slice strata (at rate 1 the output equals this program's without
// AO_RATE). With FRAME_SAMPLES, the budget is reduced where the reprojected
// history makes up the rest (ao_reproject.glsl's aoFrameSamples).
#version 450 core
#include "ao_input.glsl"
#include "ao_rate_tiles.glsl"
#include "ao_tangent_plane.glsl"
#include "common.glsl"
#include "foveation.glsl"
#include "gtao_work.glsl"
#ifdef FRAME_SAMPLES
#include "ao_reproject.glsl"
layout(binding = 1) uniform sampler2D historyCount;
#endif

layout(binding = 0) uniform sampler2D aoInput;  // RGBA32F: view normal, view z (0: sky)
layout(location = 0) out float ambientOcclusion;

uniform float radiusM;
uniform float falloffEndM;       // (1 + f/2)·R: no weight from here
uniform float falloffInvWidthM;  // 1/(f·R); f = 0: a step at R (a very large slope)
uniform float thicknessBlend;
uniform float thicknessM;
uniform uint frameIndex;

// One step of one side's search (steps 6–8 of the specification): the
// horizon cosine after the sample at screen position q. A step that does not
// count — q off screen (`counts` false), a sky texel, the centre itself, or
// arithmetic that overflowed — returns the horizon as it was.
float stepHorizon(vec2 q, bool counts, vec3 position, vec3 view, float start, float horizon,
                  vec2 size) {
  ivec2 texel = ivec2(clamp(q, vec2(0.0), size - 1.0));
  vec4 scene = texelFetch(aoInput, texel, 0);
  // The eye ray through q met by the texel's tangent plane: samples of a
  // plane lie on the plane, whatever texel they snap to.
  vec3 ray = vec3((q - aoScreenOffset) * aoInverseScreenScale, -1.0);
  float along;
  vec3 sampled = aoTangentPlaneHit(ray, texel, scene, along) ? along * ray : -scene.w * ray;
  vec3 front = sampled - position;
  // The occluder is the slab from the sample to thicknessM behind it along
  // the eye ray: its horizon point is the slab's first point within the
  // radius (the sample itself when it is), its weight the falloff at the
  // slab's point nearest to the centre.
  vec3 behind = ray * inversesqrt(dot(ray, ray));
  float toward = -dot(front, behind);  // how far the centre lies beyond the sample along the ray
  float frontDistance2 = dot(front, front);
  float nearestDepth = clamp(toward, 0.0, thicknessM);
  float nearest = length(front + nearestDepth * behind);
  float radius2 = radiusM * radiusM;
  float entryDepth =
      frontDistance2 <= radius2
          ? 0.0
          : clamp(toward - sqrt(max(0.0, toward * toward - (frontDistance2 - radius2))), 0.0,
                  nearestDepth);
  vec3 h = front + entryDepth * behind;
  float distance2 = dot(h, h);
  float c = dot(h, view) * inversesqrt(distance2);
  // Full weight to (1 − f/2)R, none from (1 + f/2)R, centred on the
  // reference's hard cut-off.
  float w = clamp((falloffEndM - nearest) * falloffInvWidthM, 0.0, 1.0);
  float weighted = start + w * (c - start);
  // `weighted` within [−1, 1] (and float rounding) also rejects a NaN from
  // overflow.
  bool valid = counts && !isSkyTexel(scene) && distance2 > 1e-12 * position.z * position.z &&
               abs(weighted) <= 1.001;
  float updated = weighted > horizon
                      ? weighted
                      : max(start, horizon + thicknessBlend * (weighted - horizon));
  return valid ? updated : horizon;
}

bool onScreen(vec2 q, vec2 size) {
  return all(greaterThanEqual(q, vec2(0.0))) && all(lessThan(q, size));
}

// ∫ cos(θ − γ)|sin θ| dθ from 0 to the horizon θ = ±acos(h) (side ±1), in
// closed form: ¼[−cos(2θ − γ) + cos γ + 2θ sin γ], with cos 2θ and sin 2θ
// from h (no trigonometry but the one acos).
float arc(float h, float side, float cosGamma, float sinGamma) {
  float sinTheta = sqrt(max(0.0, 1.0 - h * h));
  float cos2 = 2.0 * h * h - 1.0, sin2 = side * 2.0 * h * sinTheta;
  float theta = side * acos(clamp(h, -1.0, 1.0));
  return 0.25 * (-(cos2 * cosGamma + sin2 * sinGamma) + cosGamma + 2.0 * theta * sinGamma);
}

void main() {
  ivec2 samplePixel = ivec2(gl_FragCoord.xy);
  vec2 size = vec2(textureSize(aoInput, 0));
#ifdef AO_RATE
  ivec2 pixel = aoRateRepresentative(samplePixel, AO_RATE, ivec2(size));
#else
  ivec2 pixel = samplePixel;
#endif
  vec4 centreTexel = texelFetch(aoInput, pixel, 0);
  if (isSkyTexel(centreTexel)) {
    ambientOcclusion = 1.0;
    return;
  }
  vec3 position = aoViewPosition(pixel, centreTexel.w);
  vec3 normal = centreTexel.xyz;
  if (dot(normal, position) > 0.0) normal = -normal;
  vec3 view = normalize(-position);
  float normalView = dot(normal, view);

  // The radius on screen at the pixel's depth.
  float radiusPx = radiusM * aoScreenScale.x / -position.z;
  if (!(radiusPx >= 1.0)) {
    ambientOcclusion = 1.0;
    return;
  }
  // gl_FragCoord rows count from the bottom; the budget's from the top.
  int count = foveatedSampleCount(topLeftPixel(pixel, int(size.y)));
#ifdef FRAME_SAMPLES
  count = int(aoFrameSamples(float(count), texelFetch(historyCount, pixel, 0).r));
#endif
  ivec2 work = gtaoWork(count);
  float sliceNoise = gtaoSliceNoise(samplePixel, frameIndex);
  float stepNoise = gtaoStepNoise(samplePixel, frameIndex);
  vec2 centre = vec2(pixel) + 0.5;
  float inverseSteps = 1.0 / float(work.y);

  float visible = 0.0, open = 0.0;
  for (int j = 0; j < work.x; ++j) {
    float phi = PI * (float(j) + sliceNoise) / float(work.x);
    vec2 direction = vec2(cos(phi), sin(phi));
    // The slice plane holds V and ω (the view direction that moves along d
    // on screen); T is ⟂ V in it. The projected normal is (N·V)V + (N·T)T.
    vec3 omega = vec3(direction * aoInverseScreenScale, 0.0);
    vec3 tangent = normalize(omega - view * dot(omega, view));
    float normalTangent = dot(normal, tangent);
    float len = sqrt(normalView * normalView + normalTangent * normalTangent);
    if (!(len > 0.0)) continue;
    float cosGamma = normalView / len, sinGamma = normalTangent / len;
    // Each side starts at the tangent plane: cos(γ ± π/2) = ∓sin γ.
    float hPlus = -sinGamma, hMinus = sinGamma;
    bool plusOn = true, minusOn = true;
    for (int i = 0; i < work.y; ++i) {
      float u = (float(i) + stepNoise) * inverseSteps;
      vec2 offset = (1.0 + (radiusPx - 1.0) * (u * u)) * direction;
      vec2 qPlus = centre + offset, qMinus = centre - offset;
      // Off screen ends a side: the steps only move outwards, so leaving
      // every later step's horizon as it was is the same, without a branch.
      plusOn = plusOn && onScreen(qPlus, size);
      minusOn = minusOn && onScreen(qMinus, size);
      hPlus = stepHorizon(qPlus, plusOn, position, view, -sinGamma, hPlus, size);
      hMinus = stepHorizon(qMinus, minusOn, position, view, sinGamma, hMinus, size);
    }
    visible += len * (arc(hPlus, 1.0, cosGamma, sinGamma) + arc(hMinus, -1.0, cosGamma, sinGamma));
    // â₀ = cos γ + γ sin γ, through the same arithmetic at the tangent-plane
    // horizons: where nothing rises above them, visible equals open to the
    // bit whatever the driver's acos precision, and a plane gives exactly 1.
    open += len * (arc(-sinGamma, 1.0, cosGamma, sinGamma) + arc(sinGamma, -1.0, cosGamma, sinGamma));
  }
  // On a plane, the G-buffer's half-precision normals and float rounding
  // lift a horizon a little (hiding 3e-6 of the hemisphere at most on the
  // tests' oblique floor, in the CPU reference's double too); llvmpipe's
  // R16F conversion truncates, so that would be written as 1 − 2⁻¹¹. A
  // hidden share below 1e-5 (a fiftieth of R16F's step) is none.
  float hidden = open - visible;
  ambientOcclusion = open > 0.0 && hidden > 1e-5 * open ? clamp(1.0 - hidden / open, 0.0, 1.0)
                                                        : 1.0;
}
