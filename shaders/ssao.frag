// Normal-oriented hemisphere SSAO (the paper's ref. [20]): kernel samples in
// the hemisphere around the pixel's normal are projected into the depth
// buffer; a sample hidden behind the stored surface occludes. The CPU twin,
// in double precision, is engine/reference/ssao_reference.cpp; docs/ssao.md
// explains the kernel, noise, bias and rejection.
#version 450 core
#include "octahedral.glsl"
#include "view_position.glsl"
#include "ssao_sample_count.glsl"

layout(binding = 0) uniform sampler2D gDepth;    // DEPTH32F, reversed-Z, infinite far
layout(binding = 1) uniform sampler2D gNormals;  // RG16F, octahedral view-space normals
layout(location = 0) out float ambientOcclusion;

const int SSAO_MAX_KERNEL_SIZE = 64;
uniform vec3 ssaoKernel[SSAO_MAX_KERNEL_SIZE];  // tangent frame, z along the normal
uniform vec2 ssaoNoise[16];                     // (cos, sin) per pixel of the 4×4 tile
uniform int ssaoKernelSize;
uniform mat4 projection;
uniform float radiusM;
uniform float biasM;
uniform float biasDepthFactor;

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
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec2 size = vec2(textureSize(gDepth, 0));
  float depth = texelFetch(gDepth, pixel, 0).r;
  if (isSkyDepth(depth)) {
    ambientOcclusion = 1.0;
    return;
  }
  vec3 position = viewPositionFromDepth(pixel, size, depth, projection);
  vec3 normal = octahedralDecode(texelFetch(gNormals, pixel, 0).rg);
  // A normal facing away from the eye (back face, interpolation) would put
  // the hemisphere inside the surface; turn it towards the viewer.
  if (dot(normal, position) > 0.0) normal = -normal;

  vec3 tangent, bitangent;
  tangentFrame(normal, tangent, bitangent);
  vec2 rotation = ssaoNoise[(pixel.y & 3) * 4 + (pixel.x & 3)];
  vec3 t = rotation.x * tangent + rotation.y * bitangent;
  vec3 b = -rotation.y * tangent + rotation.x * bitangent;

  // Bias grows with distance: depth quantisation and the texel snap grow with it.
  float bias = biasM + biasDepthFactor * -position.z;
  int count = clamp(ssaoSampleCount(pixel), 1, ssaoKernelSize);
  float occlusion = 0.0;
  int used = 0;
  for (int i = 0; i < count; ++i) {
    vec3 k = ssaoKernel[i];
    vec3 samplePosition = position + radiusM * (k.x * t + k.y * b + k.z * normal);
    vec4 clip = projection * vec4(samplePosition, 1.0);
    if (!(clip.w > 0.0)) continue;  // behind the eye: no depth to compare with
    vec2 screen = (clip.xy / clip.w * 0.5 + 0.5) * size;
    // Off-screen samples are not counted (no dark border).
    if (!(all(greaterThanEqual(screen, vec2(0.0))) && all(lessThan(screen, size)))) continue;
    ++used;
    ivec2 texel = ivec2(screen);
    float sceneDepth = texelFetch(gDepth, texel, 0).r;
    if (isSkyDepth(sceneDepth)) continue;  // counted, unoccluded
    // The stored surface under the sample is the texel's tangent plane met by
    // the eye ray through the sample, not the texel centre's depth: at
    // grazing angles a texel spans metres of depth, and its centre would
    // self-occlude a flat floor.
    vec3 texelPosition = viewPositionFromDepth(texel, size, sceneDepth, projection);
    vec3 texelNormal = octahedralDecode(texelFetch(gNormals, texel, 0).rg);
    float sceneZ = texelPosition.z;
    float facing = dot(samplePosition, texelNormal);
    if (abs(facing) > 1e-6 * length(samplePosition)) {
      float along = dot(texelPosition, texelNormal) / facing;  // eye ray: along × samplePosition
      if (along > 0.0) sceneZ = along * samplePosition.z;
    }
    // Range check: full weight within the radius, none beyond twice it, so a
    // distant wall in front does not shadow.
    float range = 1.0 - smoothstep(radiusM, 2.0 * radiusM, abs(position.z - sceneZ));
    if (sceneZ >= samplePosition.z + bias) occlusion += range;
  }
  ambientOcclusion = used > 0 ? 1.0 - occlusion / float(used) : 1.0;
}
