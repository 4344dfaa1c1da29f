// Tiled light culling (engine/passes/light_culling.hpp): one invocation per
// TILE_SIZE × TILE_SIZE screen tile, 8 × 8 tiles a work group. The
// invocation finds the tile's nearest and farthest geometry depth, then
// tests every point and spot light's range sphere against the tile's
// view-space volume and writes the lights that reach it, in ascending index
// order, into the tile's list. No shared memory and no barriers: on
// llvmpipe a group of 256 invocations synchronising per tile cost 5× more.
// Defines: TILE_SIZE.
#version 450 core

#include "point_lights.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D depthMap;
layout(binding = 0, r32ui) writeonly uniform uimage2D tileLightCounts;
layout(std430, binding = 1) writeonly buffer TileLights { uint tileLights[]; };

uniform vec2 projectionScale;   // P[0][0], P[1][1]
uniform vec2 projectionOffset;  // P[2][0], P[2][1]
uniform float nearM;
uniform ivec2 outputSize;
uniform uint tileCapacity;      // list entries per tile
uniform float rangeMargin;      // relative: see lightReachesTile

// The tile's volume: view rays x/(−z) ∈ [slopeMin.x, slopeMax.x],
// y/(−z) ∈ [slopeMin.y, slopeMax.y], distance −z ∈ [nearDistance, farDistance].
struct TileVolume {
  vec2 slopeMin, slopeMax;
  float nearDistance, farDistance;
  vec3 boxMin, boxMax;  // its bounding box
};

// Conservative: true whenever the sphere reaches the volume. Two tests, each
// conservative alone: the sphere against the four side planes and the depth
// slab, and against the volume's bounding box (tight for a thin slab, where
// the planes are loose). The range grows by rangeMargin × (range + distance
// to the eye), far above the float rounding of the positions lighting
// reconstructs, so a pixel the light reaches is never left out. Range 0
// (unlimited) reaches every tile.
bool lightReachesTile(PointLight light, TileVolume v) {
  float range = light.positionRange.w;
  if (!(range > 0.0)) return true;
  vec3 c = light.positionRange.xyz;
  float r = range + rangeMargin * (range + length(c));
  // Side planes through the eye: inside where x ≥ slopeMin.x · (−z), and so on.
  float distance = -c.z;
  vec2 toMin = (c.xy - v.slopeMin * distance) * inversesqrt(1.0 + v.slopeMin * v.slopeMin);
  vec2 toMax = (v.slopeMax * distance - c.xy) * inversesqrt(1.0 + v.slopeMax * v.slopeMax);
  if (any(lessThan(min(toMin, toMax), vec2(-r)))) return false;
  if (distance + r < v.nearDistance || distance - r > v.farDistance) return false;
  vec3 outside = max(max(v.boxMin - c, c - v.boxMax), vec3(0.0));
  return dot(outside, outside) <= r * r;
}

void main() {
  ivec2 tile = ivec2(gl_GlobalInvocationID.xy);
  ivec2 tiles = (outputSize + TILE_SIZE - 1) / TILE_SIZE;
  if (any(greaterThanEqual(tile, tiles))) return;
  ivec2 tileMin = tile * TILE_SIZE;
  ivec2 tileMax = min(tileMin + TILE_SIZE, outputSize);
  float depthMin = 1.0e30, depthMax = 0.0;
  for (int y = tileMin.y; y < tileMax.y; ++y)
    for (int x = tileMin.x; x < tileMax.x; ++x) {
      float depth = texelFetch(depthMap, ivec2(x, y), 0).r;
      if (depth > 0.0) {  // sky (depth 0) is lit by no light
        depthMin = min(depthMin, depth);
        depthMax = max(depthMax, depth);
      }
    }
  uint listed = 0u;
  uint listStart = uint(tile.y * tiles.x + tile.x) * tileCapacity;
  if (depthMax > 0.0) {
    TileVolume v;
    // The same reconstruction as shaders/lighting.frag: x = −z·(ndc + offset)/scale.
    vec2 ndcMin = vec2(tileMin) / vec2(outputSize) * 2.0 - 1.0;
    vec2 ndcMax = vec2(tileMax) / vec2(outputSize) * 2.0 - 1.0;
    v.slopeMin = (ndcMin + projectionOffset) / projectionScale;
    v.slopeMax = (ndcMax + projectionOffset) / projectionScale;
    // Engine convention: depth = near / −z, so the largest depth is the nearest.
    v.nearDistance = nearM / depthMax;
    v.farDistance = nearM / depthMin;
    vec2 near0 = v.slopeMin * v.nearDistance, near1 = v.slopeMax * v.nearDistance;
    vec2 far0 = v.slopeMin * v.farDistance, far1 = v.slopeMax * v.farDistance;
    v.boxMin = vec3(min(near0, far0), -v.farDistance);
    v.boxMax = vec3(max(near1, far1), -v.nearDistance);
    for (int light = 0; light < pointLightCount; ++light) {
      if (!lightReachesTile(pointLights[light], v)) continue;
      if (listed < tileCapacity) tileLights[listStart + listed] = uint(light);
      ++listed;
    }
  }
  imageStore(tileLightCounts, tile, uvec4(listed > tileCapacity ? tileLightsOverflow : listed));
}
