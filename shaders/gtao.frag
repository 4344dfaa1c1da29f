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
#version 450 core
#include "ao_input.glsl"
#include "foveation.glsl"
#include "gtao_work.glsl"

layout(binding = 0) uniform sampler2D aoInput;  // RGBA32F: view normal, view z (0: sky)
layout(location = 0) out float ambientOcclusion;

uniform float radiusM;
uniform float falloffFraction;
uniform float thicknessBlend;
uniform uint frameIndex;

const float PI = 3.14159265358979;

// One side's horizon cosine after its steps (step 6–8 of the specification).
float searchHorizon(vec2 centre, vec2 direction, float side, float radiusPx, int steps,
                    float stepNoise, vec3 position, vec3 view, float start, vec2 size) {
  float horizon = start;
  for (int i = 0; i < steps; ++i) {
    float u = (float(i) + stepNoise) / float(steps);
    float t = 1.0 + (radiusPx - 1.0) * (u * u);
    vec2 q = centre + side * t * direction;
    if (!(all(greaterThanEqual(q, vec2(0.0))) && all(lessThan(q, size)))) break;
    ivec2 texel = ivec2(q);
    vec4 scene = texelFetch(aoInput, texel, 0);
    if (isSkyTexel(scene)) continue;
    // The eye ray through q met by the texel's tangent plane: samples of a
    // plane lie on the plane, whatever texel they snap to.
    vec3 ray = vec3((q - aoScreenOffset) * aoInverseScreenScale, -1.0);
    vec3 stored = aoViewPosition(texel, scene.w);
    float facing = dot(ray, scene.xyz);
    float along = dot(stored, scene.xyz) / facing;
    vec3 sampled = abs(facing) > 1e-6 * length(ray) && along > 0.0 ? along * ray
                                                                    : -scene.w * ray;
    vec3 h = sampled - position;
    float distance = length(h);
    if (!(distance > 1e-6 * -position.z)) continue;  // the centre itself: no direction
    float c = dot(h, view) / distance;
    // Full weight to (1 − f/2)R, none from (1 + f/2)R: centred on the
    // reference's hard cut-off.
    float w = falloffFraction > 0.0
                  ? clamp(((1.0 + 0.5 * falloffFraction) * radiusM - distance) /
                              (falloffFraction * radiusM), 0.0, 1.0)
                  : (distance <= radiusM ? 1.0 : 0.0);
    float weighted = start + w * (c - start);
    if (weighted > horizon) {
      horizon = weighted;
    } else {
      horizon = max(start, horizon + thicknessBlend * (weighted - horizon));
    }
  }
  return horizon;
}

// ∫ cos(θ − γ)|sin θ| dθ from 0 to θ (either sign), in closed form.
float arc(float theta, float gamma) {
  return 0.25 * (-cos(2.0 * theta - gamma) + cos(gamma) + 2.0 * theta * sin(gamma));
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec2 size = vec2(textureSize(aoInput, 0));
  vec4 centreTexel = texelFetch(aoInput, pixel, 0);
  if (isSkyTexel(centreTexel)) {
    ambientOcclusion = 1.0;
    return;
  }
  vec3 position = aoViewPosition(pixel, centreTexel.w);
  vec3 normal = centreTexel.xyz;
  if (dot(normal, position) > 0.0) normal = -normal;
  vec3 view = normalize(-position);

  float radiusPx = radiusM * aoScreenScale.x / -position.z;
  if (!(radiusPx >= 1.0)) {
    ambientOcclusion = 1.0;
    return;
  }
  // gl_FragCoord rows count from the bottom; the budget's from the top.
  ivec2 work = gtaoWork(foveatedSampleCount(ivec2(pixel.x, int(size.y) - 1 - pixel.y)));
  float sliceNoise = gtaoSliceNoise(pixel, frameIndex);
  float stepNoise = gtaoStepNoise(pixel, frameIndex);
  vec2 centre = vec2(pixel) + 0.5;

  float visible = 0.0, open = 0.0;
  for (int j = 0; j < work.x; ++j) {
    float phi = PI * (float(j) + sliceNoise) / float(work.x);
    vec2 direction = vec2(cos(phi), sin(phi));
    vec3 omega = normalize(vec3(direction * aoInverseScreenScale, 0.0));
    vec3 tangent = normalize(omega - view * dot(omega, view));
    vec3 axis = cross(view, tangent);
    vec3 projected = normal - axis * dot(normal, axis);
    float len = length(projected);
    if (!(len > 0.0)) continue;
    float cosGamma = clamp(dot(projected, view) / len, -1.0, 1.0);
    float gamma = (dot(projected, tangent) >= 0.0 ? 1.0 : -1.0) * acos(cosGamma);
    float startPlus = -sin(gamma), startMinus = sin(gamma);
    float hPlus = searchHorizon(centre, direction, 1.0, radiusPx, work.y, stepNoise, position,
                                view, startPlus, size);
    float hMinus = searchHorizon(centre, direction, -1.0, radiusPx, work.y, stepNoise, position,
                                 view, startMinus, size);
    float thetaPlus = acos(clamp(hPlus, -1.0, 1.0));
    float thetaMinus = -acos(clamp(hMinus, -1.0, 1.0));
    visible += len * (arc(thetaPlus, gamma) + arc(thetaMinus, gamma));
    open += len * (cosGamma + gamma * sin(gamma));
  }
  ambientOcclusion = open > 0.0 ? clamp(visible / open, 0.0, 1.0) : 1.0;
}
