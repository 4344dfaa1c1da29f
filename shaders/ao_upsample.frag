// Multi-rate AO's last step (passes/ao_upsample.hpp): the AO at the render
// size, drawn over runs of tiles (scissored fullscreen triangles) with the variant of the
// tiles' rate (AO_RATE 1, 2 or 4). A full-rate tile copies the full-rate
// AO. A half- or quarter-rate pixel takes the 2 × 2 blurred samples of its
// rate's grid around it, weighted bilinearly by position and, as the
// bilateral blur does, by each sample's distance from the pixel's tangent
// plane (relative to the pixel's view depth) and the angle between their
// normals (joint bilateral upsampling): a sample across a depth edge weighs
// nothing, so one surface's AO does not bleed onto another. Where all four
// are rejected the pixel takes the sample nearest its tangent plane among
// samples that bracket it. Sky is 1. With BLEND (tiles next to a finer
// tile) the AO blends linearly, over half a tile, into the finer rate's near
// that tile, so rates meet without a step.
#version 450 core
#include "ao_input.glsl"
#include "ao_rate_tiles.glsl"
#include "bilateral_weights.glsl"
#include "common.glsl"

#ifndef AO_RATE
#define AO_RATE 2
#endif

layout(binding = 0) uniform sampler2D aoInput;  // RGBA32F: view normal, view z (0: sky)
layout(binding = 1) uniform usampler2D aoRateTiles;
layout(binding = 2) uniform sampler2D fullRateAo;     // R16F at the render size
layout(binding = 3) uniform sampler2D halfRateAo;     // R16F, ceil(size / 2)
layout(binding = 4) uniform sampler2D quarterRateAo;  // R16F, ceil(size / 4)
layout(location = 0) out float ambientOcclusion;

uniform float relativeDepthThreshold;  // plane distance / view depth giving weight 0
uniform float normalCosThreshold;      // cos of the normal angle giving weight 0

struct Upsampling {
  vec3 position, normal;
  float planeTolerance;
  float sum, weights;
  float nearestDistance, nearestAo;  // the sample nearest the tangent plane so far
};

// Sample s of the grid: into the nearest-sample search, and with weight
// `bilinear` times its depth and normal weights into the sum.
void addSample(inout Upsampling u, sampler2D lowAo, int rate, ivec2 s, ivec2 size,
               float bilinear) {
  const ivec2 clamped = clamp(s, ivec2(0), textureSize(lowAo, 0) - 1);
  const ivec2 source = aoRateRepresentative(clamped, rate, size);
  const vec4 texel = texelFetch(aoInput, source, 0);
  if (isSkyTexel(texel)) return;
  const float ao = texelFetch(lowAo, clamped, 0).r;
  const float planeDistance =
      bilateralPlaneDistance(aoViewPosition(source, texel.w), u.position, u.normal);
  if (planeDistance < u.nearestDistance) {
    u.nearestDistance = planeDistance;
    u.nearestAo = ao;
  }
  const float depthWeight = bilateralDepthWeight(planeDistance, u.planeTolerance);
  const float normalWeight = bilateralNormalWeight(u.normal, texel.xyz, normalCosThreshold);
  const float w = bilinear * depthWeight * normalWeight;
  u.sum += w * ao;
  u.weights += w;
}

// The AO at `pixel` from rate `rate`'s grid of blurred samples.
float upsample(sampler2D lowAo, int rate, ivec2 pixel, ivec2 size, vec4 centre) {
  Upsampling u;
  u.position = aoViewPosition(pixel, centre.w);
  u.normal = centre.xyz;
  u.planeTolerance = bilateralPlaneTolerance(relativeDepthThreshold, u.position.z);
  u.sum = 0.0;
  u.weights = 0.0;
  u.nearestDistance = 3.4e38;
  u.nearestAo = 1.0;
  // Sample k's pixel centre is at rate·k + offset + 0.5 (ao_rate_tiles.glsl);
  // the blur's window [k − 2, k + 1] centres blurred sample k half a sample
  // before it. Full-rate tiles show the blur's half-pixel shift too, so pixel
  // p reads position p (not p + 0.5): t is that position on the grid of
  // blurred samples.
  const vec2 offset = vec2(aoRateSampleOffset(rate, size));
  const vec2 t = (vec2(pixel) - offset - 0.5) / float(rate) + 0.5;
  const ivec2 first = ivec2(floor(t));
  const vec2 f = t - vec2(first);
  addSample(u, lowAo, rate, first, size, (1.0 - f.x) * (1.0 - f.y));
  addSample(u, lowAo, rate, first + ivec2(1, 0), size, f.x * (1.0 - f.y));
  addSample(u, lowAo, rate, first + ivec2(0, 1), size, (1.0 - f.x) * f.y);
  addSample(u, lowAo, rate, first + ivec2(1, 1), size, f.x * f.y);
  if (u.weights > 1e-6) return u.sum / u.weights;
  // At half rate the pixels of samples first and first + 1 lie on either
  // side of the pixel (or on it); at quarter rate both may lie past it, so
  // the samples whose pixels bracket it join the search for the nearest.
  if (rate == 4) {
    const ivec2 bracket = ivec2(floor((vec2(pixel) - offset) / float(rate)));
    addSample(u, lowAo, rate, bracket, size, 0.0);
    addSample(u, lowAo, rate, bracket + ivec2(1, 0), size, 0.0);
    addSample(u, lowAo, rate, bracket + ivec2(0, 1), size, 0.0);
    addSample(u, lowAo, rate, bracket + ivec2(1, 1), size, 0.0);
  }
  return u.nearestAo;
}

// The distance (render pixels) from the pixel at `inTile` (its centre's
// place in its tile, top-left origin) to the nearest neighbour tile whose
// bit is set in `neighbours` (bit k: (dx, dy) in row order, dy down, the
// centre left out), or a large value when none is.
float distanceToNeighbours(uint neighbours, vec2 inTile, float tileSize) {
  float nearest = 3.4e38;
  int k = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      if ((neighbours & (1u << uint(k))) != 0u) {
        const vec2 gap = vec2(dx < 0 ? inTile.x : dx > 0 ? tileSize - inTile.x : 0.0,
                              dy < 0 ? inTile.y : dy > 0 ? tileSize - inTile.y : 0.0);
        nearest = min(nearest, length(gap));
      }
      ++k;
    }
  return nearest;
}

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
#if AO_RATE == 1
  ambientOcclusion = texelFetch(fullRateAo, pixel, 0).r;
#else
  const ivec2 size = textureSize(aoInput, 0);
  const vec4 centre = texelFetch(aoInput, pixel, 0);
  if (isSkyTexel(centre)) {
    ambientOcclusion = 1.0;
    return;
  }
#if AO_RATE == 2
  float ao = upsample(halfRateAo, 2, pixel, size, centre);
#else
  float ao = upsample(quarterRateAo, 4, pixel, size, centre);
#endif
#ifdef BLEND
  // First towards half rate (for a quarter-rate tile), then towards full.
  const uint code = aoRateTileCode(aoRateTiles, pixel, size.y);
  const float tileSize = float(aoRateTileSizePx);
  const float blendPx = 0.5 * tileSize;
  const vec2 inTile = vec2(topLeftPixel(pixel, size.y) % aoRateTileSizePx) + 0.5;
#if AO_RATE == 4
  const float toHalf = distanceToNeighbours((code >> 16) & 0xffu, inTile, tileSize);
  if (toHalf < blendPx)
    ao = mix(upsample(halfRateAo, 2, pixel, size, centre), ao, toHalf / blendPx);
#endif
  const float toFull = distanceToNeighbours((code >> 8) & 0xffu, inTile, tileSize);
  if (toFull < blendPx) ao = mix(texelFetch(fullRateAo, pixel, 0).r, ao, toFull / blendPx);
#endif
  ambientOcclusion = ao;
#endif
}
