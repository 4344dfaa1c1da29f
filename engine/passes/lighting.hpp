#pragma once
// Deferred Phong lighting (Blinn-Phong, energy-normalised specular) from the
// G-buffer into an HDR RGBA16F image:
//
//   lit = ambient · albedo · AO
//       + Σ directional  E · (albedo · N·L + specular)
//       + Σ point / spot E · window(d, range) / max(d², dmin²) · (albedo · N·L + specular)
//   specular = specColor · (n + 8) / 8π · (N·H)^n   (where N·L > 0)
//
// E is colour × intensity (glTF's lux / candela taken as Phong light
// strength), window(d, r) = saturate(1 − (d/r)⁴)² is glTF's recommended smooth
// range falloff (1 when r = 0: unlimited). Sky pixels (depth 0) get
// `skyColor`. Values are clamped to 65000 so RGBA16F never stores infinity.
//
// AO multiplies the ambient term only (the physically meaningful place:
// it is an estimate of ambient visibility). The paper blends AO with the
// whole Phong image; `aoOnAllTerms` gives that look for viewing. AO is
// applied here and nowhere else (composite does not touch it).
//
// Variants: AO (an ao texture is read: with AO off the lighting pass does
// not read it, so the graph culls the SSAO and blur passes), AO_ALL_TERMS,
// POINT_LIGHTS (the SSBO loop; left out when the scene has none), SPECULAR.
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/render/light_list.hpp"

namespace fovea::passes {

inline constexpr int maxDirectionalLights = 4;

struct LightingInputs {
  graph::Texture depth, normals, albedo, specular;
  graph::Texture ao;  // optional: invalid means no AO (and the AO passes get culled)
  glm::mat4 projection{1.0f};
  render::SceneLights lights;
};

struct LightingSettings {
  glm::vec3 ambient{0.15f};  // ambient radiance
  glm::vec3 skyColor{0.0f};
  bool aoOnAllTerms = false;
  bool specular = true;             // scene feature "specular"
  float minLightDistanceM = 0.01f;  // inverse-square clamp next to a light
};

struct LightingOutputs {
  graph::Texture lit;  // RGBA16F, linear
};

struct LightingVariant {
  bool ao = false;
  bool aoOnAllTerms = false;
  bool pointLights = false;
  bool specular = false;
};
gpu::ShaderProgramDesc lightingProgram(const LightingVariant& variant);
std::vector<gpu::ShaderProgramDesc> lightingShaderPrograms();

// Compiles the one variant these inputs need and uploads the point lights.
// More than maxDirectionalLights directional lights is an error.
core::Result<LightingOutputs> addLightingPass(graph::RenderGraph& graph,
                                              gpu::ShaderLibrary& shaders,
                                              const LightingInputs& inputs,
                                              const LightingSettings& settings = {});

}  // namespace fovea::passes
