// Deferred Blinn-Phong lighting; the model is written out in
// engine/passes/lighting.hpp and its CPU twin is engine/reference/lighting.cpp.
// Variants: AO, AO_ALL_TERMS, POINT_LIGHTS, TILED_LIGHTS (with POINT_LIGHTS:
// each pixel shades with its tile's list from light_culling.comp),
// SPOT_LIGHTS (with POINT_LIGHTS: the cone code, only when a light is a
// spot), POINT_LIGHT_BLOCK = N (the lights in a uniform block,
// point_lights.glsl), TILE_LIST_TEXTURE (with TILED_LIGHTS: the lists
// through a buffer texture, not a storage buffer), BOTTOM_TESTED_LOOPS (the
// light loops as do-whiles, below), SPECULAR;
// MAX_DIRECTIONAL_LIGHTS. llvmpipe runs both sides of every branch under
// masks, so code a light does not need costs every light of every pixel:
// the spot cone is compiled in only for scenes that have a spot light.
#version 450 core

#include "common.glsl"
#include "octahedral.glsl"
#include "view_position.glsl"

layout(binding = 0) uniform sampler2D depthMap;
layout(binding = 1) uniform sampler2D normalMap;
layout(binding = 2) uniform sampler2D albedoMap;  // sRGB: texelFetch returns linear
#ifdef SPECULAR
layout(binding = 3) uniform sampler2D specularMap;
#endif
#ifdef AO
layout(binding = 4) uniform sampler2D aoMap;
// The exponent on AO (engine/passes/lighting.hpp): at 1 the AO is used as
// read, with no pow, so the image is bit for bit the one before the
// intensity existed; at 0 none is applied (pow(0, 0) is undefined in GLSL).
uniform float aoIntensity;
#endif

uniform vec2 projectionScale;   // P[0][0], P[1][1]
uniform vec2 projectionOffset;  // P[2][0], P[2][1]
uniform float nearM;
uniform vec2 outputSize;
uniform vec3 ambient;
uniform vec3 skyColor;
uniform float minLightDistance;

uniform int directionalCount;
uniform vec3 directionalDirection[MAX_DIRECTIONAL_LIGHTS];
uniform vec3 directionalRadiance[MAX_DIRECTIONAL_LIGHTS];

#ifdef POINT_LIGHTS
#include "point_lights.glsl"
#ifdef TILED_LIGHTS
layout(binding = 5) uniform usampler2D tileLightCounts;  // lights listed, or tileLightsOverflow
#ifdef TILE_LIST_TEXTURE
layout(binding = 6) uniform usamplerBuffer tileLightList;  // a gather per load on llvmpipe
#define TILE_LIGHT(i) texelFetch(tileLightList, int(i)).r
#else
layout(std430, binding = 1) readonly buffer TileLights { uint tileLights[]; };
#define TILE_LIGHT(i) tileLights[i]
#endif
uniform uint tileCapacity;
uniform int tileSizePx;
#endif
#endif

layout(location = 0) out vec4 outColor;

const float maxHalf = 65000.0;  // below RGBA16F's largest finite value

struct Surface {
  vec3 position;
  vec3 normal;
  vec3 view;  // unit, surface to eye
  vec3 albedo;
  vec3 specular;
  float shininess;
};

// Diffuse + specular response to unit irradiance from direction l (surface to light).
vec3 phong(Surface s, vec3 l) {
  float nDotL = dot(s.normal, l);
  if (nDotL <= 0.0) return vec3(0.0);
  vec3 result = s.albedo * nDotL;
#ifdef SPECULAR
  vec3 h = s.view + l;
  float hLength2 = dot(h, h);
  // h = 0 only when light and eye are exactly opposite: no highlight there.
  if (hLength2 > 1e-12) {
    float nDotH = max(dot(s.normal, h * inversesqrt(hLength2)), 0.0);
    result += s.specular * ((s.shininess + 8.0) / (8.0 * PI)) * pow(nDotH, s.shininess) * nDotL;
  }
#endif
  return result;
}

#ifdef POINT_LIGHTS
vec3 pointLight(Surface s, PointLight light) {
  vec3 toLight = light.positionRange.xyz - s.position;
  float d2 = dot(toLight, toLight);
  float range = light.positionRange.w;
  float window = 1.0;
  if (range > 0.0) {
    // saturate(1 − (d/r)⁴)², with (d/r)⁴ = (d²/r²)²: no square root needed.
    float q = d2 / (range * range);
    window = saturate(1.0 - q * q);
    window *= window;
    if (window <= 0.0) return vec3(0.0);
  }
  float attenuation = window / max(d2, minLightDistance * minLightDistance);
  // At the light's own position any direction is as good: take the normal.
  vec3 l = d2 > 1e-20 ? toLight * inversesqrt(d2) : s.normal;
#ifdef SPOT_LIGHTS
  float cosOuter = light.spotDirectionCosOuter.w;
  if (cosOuter >= -1.0) {
    float cosAngle = dot(-l, light.spotDirectionCosOuter.xyz);
    float cosInner = light.radianceCosInner.w;
    attenuation *= smoothstep(cosOuter, max(cosInner, cosOuter + 1e-4), cosAngle);
  }
#endif
  return light.radianceCosInner.rgb * attenuation * phong(s, l);
}
#endif

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(depthMap, pixel, 0).r;
  if (!(depth > 0.0)) {
    outColor = vec4(skyColor, 1.0);
    return;
  }
  Surface s;
  // Not viewZFromDepth: the lighting's CPU twin takes depth as it is, with no
  // clamp to the near plane.
  float z = -nearM / depth;
  s.position =
      viewPositionFromNdc(pixelCentreNdc(pixel, outputSize), z, projectionScale, projectionOffset);
  s.normal = octahedralDecode(texelFetch(normalMap, pixel, 0).rg);
  s.view = normalize(-s.position);
  s.albedo = texelFetch(albedoMap, pixel, 0).rgb;
#ifdef SPECULAR
  vec4 spec = texelFetch(specularMap, pixel, 0);
  s.specular = spec.rgb;
  s.shininess = exp2(spec.a * 11.0);
#else
  s.specular = vec3(0.0);
  s.shininess = 1.0;
#endif

  float ao = 1.0;
#ifdef AO
  ao = saturate(texelFetch(aoMap, pixel, 0).r);
  if (aoIntensity != 1.0) ao = aoIntensity == 0.0 ? 1.0 : pow(ao, aoIntensity);
#endif

  vec3 direct = vec3(0.0);
#ifdef BOTTOM_TESTED_LOOPS
  // The loops as guarded do-whiles. llvmpipe tests a for loop's condition at
  // the top and breaks under the mask, then runs the rest of the body with
  // every lane off before it finds none left: one wasted light per loop. A
  // do-while tests at the bottom and leaves at once. The same sums in the
  // same order; an overflowed tile takes every light in the list's loop.
  if (directionalCount > 0) {
    int i = 0;
    do {
      direct += directionalRadiance[i] * phong(s, -directionalDirection[i]);
    } while (++i < directionalCount);
  }
#ifdef POINT_LIGHTS
#ifdef TILED_LIGHTS
  ivec2 tile = pixel / tileSizePx;
  uint listed = texelFetch(tileLightCounts, tile, 0).r;
  bool overflow = listed == tileLightsOverflow;
  uint count = overflow ? uint(pointLightCount) : listed;
  uint first = uint(tile.y * textureSize(tileLightCounts, 0).x + tile.x) * tileCapacity;
  if (count > 0u) {
    uint k = 0u;
    do {
      uint entry = TILE_LIGHT(first + min(k, tileCapacity - 1u));  // in range when overflowed
      direct += pointLight(s, pointLights[overflow ? k : entry]);
    } while (++k < count);
  }
#else
  if (pointLightCount > 0) {
    int i = 0;
    do {
      direct += pointLight(s, pointLights[i]);
    } while (++i < pointLightCount);
  }
#endif
#endif
#else  // the first version's loops (LightingPaths::baseline())
  for (int i = 0; i < directionalCount; ++i)
    direct += directionalRadiance[i] * phong(s, -directionalDirection[i]);
#ifdef POINT_LIGHTS
#ifdef TILED_LIGHTS
  // The tile's lights in ascending order: the unculled sum less terms that are exactly 0.
  ivec2 tile = pixel / tileSizePx;
  uint listed = texelFetch(tileLightCounts, tile, 0).r;
  if (listed == tileLightsOverflow) {
    for (int i = 0; i < pointLightCount; ++i) direct += pointLight(s, pointLights[i]);
  } else {
    uint first = uint(tile.y * textureSize(tileLightCounts, 0).x + tile.x) * tileCapacity;
    for (uint k = 0u; k < listed; ++k) direct += pointLight(s, pointLights[TILE_LIGHT(first + k)]);
  }
#else
  for (int i = 0; i < pointLightCount; ++i) direct += pointLight(s, pointLights[i]);
#endif
#endif
#endif

  vec3 color = ambient * s.albedo * ao;
#ifdef AO_ALL_TERMS
  color += direct * ao;
#else
  color += direct;
#endif
  outColor = vec4(min(color, vec3(maxHalf)), 1.0);
}
