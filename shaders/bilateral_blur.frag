// Depth- and normal-aware 4×4 blur of the raw SSAO: the window [x−2, x+1] ×
// [y−2, y+1] holds each pixel of the 4×4 rotation tile exactly once, so on a
// surface the noise pattern averages out (the result is shifted by half a
// pixel). A neighbour's weight falls with its distance from the centre's
// tangent plane, relative to the centre's view depth (scale-free, and flat
// floors at grazing angles keep full weight), and with the angle between the
// normals. The centre always has weight 1, so a pixel whose neighbours are
// all rejected keeps its value. CPU twin: engine/reference/bilateral_blur_reference.cpp.
#version 450 core
#include "octahedral.glsl"
#include "view_position.glsl"

layout(binding = 0) uniform sampler2D rawAo;     // R16F
layout(binding = 1) uniform sampler2D gDepth;    // DEPTH32F, reversed-Z, infinite far
layout(binding = 2) uniform sampler2D gNormals;  // RG16F, octahedral
layout(location = 0) out float ambientOcclusion;

uniform mat4 projection;
uniform float relativeDepthThreshold;  // plane distance / view depth giving weight 0
uniform float normalCosThreshold;      // cos of the normal angle giving weight 0

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(gDepth, 0);
  float centre = texelFetch(rawAo, pixel, 0).r;
  float depth = texelFetch(gDepth, pixel, 0).r;
  if (isSkyDepth(depth)) {
    ambientOcclusion = centre;
    return;
  }
  vec3 position = viewPositionFromDepth(pixel, vec2(size), depth, projection);
  vec3 normal = octahedralDecode(texelFetch(gNormals, pixel, 0).rg);
  float planeTolerance = relativeDepthThreshold * -position.z;

  float sum = centre, weights = 1.0;
  for (int dy = -2; dy <= 1; ++dy)
    for (int dx = -2; dx <= 1; ++dx) {
      ivec2 q = pixel + ivec2(dx, dy);
      if ((dx == 0 && dy == 0) || any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size)))
        continue;
      float qDepth = texelFetch(gDepth, q, 0).r;
      if (isSkyDepth(qDepth)) continue;
      vec3 qPosition = viewPositionFromDepth(q, vec2(size), qDepth, projection);
      float planeDistance = abs(dot(qPosition - position, normal));
      float depthWeight = clamp(1.0 - planeDistance / planeTolerance, 0.0, 1.0);
      float cosAngle = dot(normal, octahedralDecode(texelFetch(gNormals, q, 0).rg));
      float normalWeight =
          clamp((cosAngle - normalCosThreshold) / (1.0 - normalCosThreshold), 0.0, 1.0);
      float w = depthWeight * normalWeight;
      sum += w * texelFetch(rawAo, q, 0).r;
      weights += w;
    }
  ambientOcclusion = sum / weights;
}
