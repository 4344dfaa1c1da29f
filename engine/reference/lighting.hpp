#pragma once
// CPU reference of the deferred lighting pass (engine/passes/lighting.hpp has
// the model), written separately from shaders/lighting.frag, in double
// precision, from G-buffer arrays as a test reads them back. gpu tests hold
// the GPU image to this one.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::reference {

// A G-buffer in the client layouts Texture2D::readBytes/readFloats give:
// rows bottom to top, as GL stores them.
struct CpuGBuffer {
  int width = 0;
  int height = 0;
  std::vector<float> depth;            // reversed Z: near / −z, 0 for sky
  std::vector<float> normals;          // 2 per pixel, octahedral
  std::vector<std::uint8_t> albedo;    // 4 per pixel, sRGB-encoded rgb
  std::vector<std::uint8_t> specular;  // 4 per pixel, sRGB rgb, a = log2(shininess)/11 × 255
  std::vector<float> ao;               // 1 per pixel; empty: no AO
};

struct ReferenceDirectionalLight {
  glm::vec3 directionView{0.0f, 0.0f, -1.0f};  // the way the light travels
  glm::vec3 radiance{1.0f};
};

struct ReferencePointLight {
  glm::vec3 positionView{0.0f};
  float rangeM = 0.0f;
  glm::vec3 radiance{1.0f};
  glm::vec3 spotDirectionView{0.0f, 0.0f, -1.0f};
  float cosInner = -1.0f;
  float cosOuter = -2.0f;  // < −1: a point light
};

struct ReferenceLightingParams {
  glm::mat4 projection{1.0f};  // reversed-Z infinite perspective
  glm::vec3 ambient{0.15f};
  glm::vec3 skyColor{0.0f};
  bool aoOnAllTerms = false;
  double aoIntensity = 1.0;  // the exponent on AO (appliedAo)
  bool specular = true;
  float minLightDistanceM = 0.01f;
  std::vector<ReferenceDirectionalLight> directional;
  std::vector<ReferencePointLight> points;
};

// Linear RGB per pixel, same row order as the input.
std::vector<glm::vec3> referenceLighting(const CpuGBuffer& gbuffer,
                                         const ReferenceLightingParams& params);

// The factor AO contributes where it is applied, the one place the CPU
// references (this lighting, displayed_luminance's lit frame) turn an AO
// value into light: AO clamped to [0, 1], raised to `intensity` (1: itself,
// no pow; 0: 1, none applied), as shaders/lighting.frag does.
double appliedAo(double ao, double intensity);

// IEC 61966-2-1 decoding of one 8-bit sRGB value.
double srgbByteToLinear(std::uint8_t value);

}  // namespace fovea::reference
