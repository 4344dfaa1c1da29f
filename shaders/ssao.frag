// Normal-oriented hemisphere SSAO (the paper's ref. [20]): kernel samples in
// the hemisphere around the pixel's normal are projected into the depth
// buffer; a sample hidden behind the stored surface occludes. The CPU twin,
// in double precision, is engine/reference/ssao_reference.cpp; docs/ssao.md
// explains the kernel, noise, bias and rejection.
//
// One program for full-frame and gaze-dependent SSAO: the per-pixel count
// comes from the frame's sample budget (foveation.glsl), uniform in full mode.
// Each sample costs one fetch of the decoded AO input (ao_input.glsl).
//
// With AO_RATE defined (1, 2 or 4: multi-rate AO, ao_rate_tiles.glsl) the
// output is the grid of that rate, drawn over runs of tiles (scissored):
// each fragment is one sample standing for a render pixel, whose depth,
// normal and budget it uses, with the 4 × 4 noise indexed by the sample's
// own position (at rate 1 the pixel's, so the output equals this program
// without AO_RATE).
#version 450 core
#include "ao_input.glsl"
#include "ao_rate_tiles.glsl"
#include "ao_tangent_plane.glsl"
#include "foveation.glsl"
#ifdef FRAME_SAMPLES
// Temporal accumulation's work reduction (passes/ao_temporal.hpp): the
// reprojected history's count h per render pixel; aoFrameSamples(N, h).
#include "ao_reproject.glsl"
layout(binding = 1) uniform sampler2D historyCount;
#endif

layout(binding = 0) uniform sampler2D aoInput;  // RGBA32F: view normal, view z (0: sky)
layout(location = 0) out float ambientOcclusion;

uniform vec3 ssaoKernel[FOVEA_MAX_SAMPLES];  // tangent frame, z along the normal
uniform vec2 ssaoNoise[16];                  // (cos, sin) per pixel of the 4×4 tile
uniform int ssaoKernelSize;
uniform float radiusM;
uniform float biasM;
uniform float biasDepthFactor;
// Per-frame rotation (passes/ssao.hpp, SsaoSettings::frameIndex), for pixels
// with fewer samples than the kernel only: frame f starts at kernel sample
// (f·N) mod kernelSize and turns the noise by f · golden angle, (cos, sin)
// here, so over frames the periphery's few samples walk the whole kernel.
uniform uint ssaoFrameIndex;
uniform vec2 ssaoFrameRotation;

// An orthonormal tangent frame for any unit n, without the 1/(1+z) blow-up
// of naive constructions (Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited"): grazing and back-facing normals work as well as frontal ones.
void tangentFrame(vec3 n, out vec3 t, out vec3 b) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float c = n.x * n.y * a;
  t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
  b = vec3(c, s + n.y * n.y * a, -n.y);
}

void main() {
  ivec2 samplePixel = ivec2(gl_FragCoord.xy);
  vec2 size = vec2(textureSize(aoInput, 0));
#ifdef AO_RATE
  ivec2 pixel = aoRateRepresentative(samplePixel, AO_RATE, ivec2(size));
#else
  ivec2 pixel = samplePixel;
#endif
  vec4 centre = texelFetch(aoInput, pixel, 0);
  if (isSkyTexel(centre)) {
    ambientOcclusion = 1.0;
    return;
  }
  vec3 position = aoViewPosition(pixel, centre.w);
  vec3 normal = centre.xyz;
  // A normal facing away from the eye (back face, interpolation) would put
  // the hemisphere inside the surface; turn it towards the viewer.
  if (dot(normal, position) > 0.0) normal = -normal;

  // gl_FragCoord rows count from the bottom; the budget's from the top.
  int count = clamp(foveatedSampleCount(topLeftPixel(pixel, int(size.y))), 1, ssaoKernelSize);
#ifdef FRAME_SAMPLES
  count = int(aoFrameSamples(float(count), texelFetch(historyCount, pixel, 0).r));
#endif
  vec3 tangent, bitangent;
  tangentFrame(normal, tangent, bitangent);
  vec2 rotation = ssaoNoise[(samplePixel.y & 3) * 4 + (samplePixel.x & 3)];
  int start = 0;
  // Where count == kernelSize (the fovea, full mode) nothing turns: the
  // output is frame 0's, bit for bit, for every frame index.
  if (count < ssaoKernelSize && ssaoFrameIndex != 0u) {
    uint kernelSize = uint(ssaoKernelSize);
    start = int(((ssaoFrameIndex % kernelSize) * uint(count)) % kernelSize);
    rotation = vec2(rotation.x * ssaoFrameRotation.x - rotation.y * ssaoFrameRotation.y,
                    rotation.x * ssaoFrameRotation.y + rotation.y * ssaoFrameRotation.x);
  }
  vec3 t = rotation.x * tangent + rotation.y * bitangent;
  vec3 b = -rotation.y * tangent + rotation.x * bitangent;

  // Bias grows with distance: depth quantisation and the texel snap grow with it.
  float bias = biasM + biasDepthFactor * -position.z;
  float occlusion = 0.0;
  int used = 0;
  for (int i = 0; i < count; ++i) {
    int index = start + i;
    if (index >= ssaoKernelSize) index -= ssaoKernelSize;
    vec3 k = ssaoKernel[index];
    vec3 samplePosition = position + radiusM * (k.x * t + k.y * b + k.z * normal);
    if (!(samplePosition.z < 0.0)) continue;  // behind the eye: no depth to compare with
    vec2 screen = aoScreenPosition(samplePosition);
    // Off-screen samples are not counted (no dark border).
    if (!(all(greaterThanEqual(screen, vec2(0.0))) && all(lessThan(screen, size)))) continue;
    ++used;
    ivec2 texel = ivec2(screen);
    vec4 scene = texelFetch(aoInput, texel, 0);
    if (isSkyTexel(scene)) continue;  // counted, unoccluded
    // The stored surface under the sample: the texel's tangent plane met by
    // the eye ray through the sample.
    float sceneZ = scene.w;
    float along;
    if (aoTangentPlaneHit(samplePosition, texel, scene, along)) sceneZ = along * samplePosition.z;
    // Range check: full weight within the radius, none beyond twice it, so a
    // distant wall in front does not shadow.
    float range = 1.0 - smoothstep(radiusM, 2.0 * radiusM, abs(position.z - sceneZ));
    if (sceneZ >= samplePosition.z + bias) occlusion += range;
  }
  ambientOcclusion = used > 0 ? 1.0 - occlusion / float(used) : 1.0;
}
