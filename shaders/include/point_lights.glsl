// The frame's point and spot lights as the lighting and light-culling passes
// read them (std430; engine/passes/light_culling.cpp packs it as
// GpuPointLight). Binding 0: a storage buffer, or with POINT_LIGHT_BLOCK = N
// a uniform block of N lights (std140 lays the struct out as std430 does,
// 48 bytes a light). On llvmpipe a uniform block is much cheaper to index
// per pixel: a storage-buffer load walks the lanes one by one with a branch
// each, a uniform-block load with a per-pixel index is one gather.
#ifndef FOVEA_POINT_LIGHTS_GLSL
#define FOVEA_POINT_LIGHTS_GLSL

struct PointLight {
  vec4 positionRange;          // view-space position, range (0: unlimited)
  vec4 radianceCosInner;       // colour × intensity, spot inner cone cosine
  vec4 spotDirectionCosOuter;  // spot direction (view), outer cosine (< −1: point light)
};
#ifdef POINT_LIGHT_BLOCK
layout(std140, binding = 0) uniform PointLightBlock { PointLight pointLights[POINT_LIGHT_BLOCK]; };
#else
layout(std430, binding = 0) readonly buffer PointLights { PointLight pointLights[]; };
#endif
uniform int pointLightCount;

// What a tile's count in the light-tile texture means when the tile had more
// lights than its list holds: shade that tile with every light.
const uint tileLightsOverflow = 0xFFFFFFFFu;

#endif  // FOVEA_POINT_LIGHTS_GLSL
