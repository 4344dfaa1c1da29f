#pragma once
// Deferred Phong lighting (Blinn-Phong, energy-normalised specular) from the
// G-buffer into an HDR RGBA16F image:
//
//   lit = ambient · albedo · AO^k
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
// applied here and nowhere else (composite does not touch it). k is the AO
// intensity (`LightingInputs::aoIntensity`, GdSsaoSettings::intensity): 1
// applies the AO as estimated, and then the shader skips the power, so the
// image is bit for bit the one without it; 0 applies none. Its CPU twin is
// reference::appliedAo.
//
// Point and spot lights: by default the pass adds the tiled light-culling
// compute pass before itself (light_culling.hpp) and each pixel loops over
// its 16 × 16 tile's list only: the same sum as over every light, less
// terms that are exactly 0 (the window is 0 beyond the range; lights of
// range 0 are in every list). A tile whose list overflowed is shaded with
// every light. `lightCulling = none` loops over every light at every pixel:
// kept for scenes with a handful of lights, where the cull dispatch costs
// more than it saves, and as the baseline the bench measures against
// (tests/bench/lighting/lighting_cost). Both loops call the one pointLight() of
// shaders/lighting.frag.
//
// Variants: AO (an ao texture is read: with AO off the lighting pass does
// not read it, so the graph culls the SSAO and blur passes), AO_ALL_TERMS,
// POINT_LIGHTS (the light loop; left out when the scene has none, and with
// it the cull pass), TILED_LIGHTS (the tile lists), SPOT_LIGHTS (the cone
// code, only when a light is a spot), POINT_LIGHT_BLOCK (the lights in a
// uniform block instead of an SSBO), TILE_LIST_TEXTURE (the lists through a
// buffer texture instead of the SSBO), BOTTOM_TESTED_LOOPS (the loops as
// do-whiles), SPECULAR. The last four change how
// the shader reads its data, never the image (`LightingPaths`): on llvmpipe
// a storage-buffer load walks the pixels of a SIMD vector one by one, and
// both sides of every branch run under masks, so each costs every light of
// every pixel (docs/deferred.md has the measurements).
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/light_culling.hpp"
#include "engine/render/light_list.hpp"

namespace fovea::passes {

inline constexpr int maxDirectionalLights = 4;
// Lights a uniform block holds: 16 KB (GL_MAX_UNIFORM_BLOCK_SIZE is at least
// that on every GL 4.5 driver) over 48 bytes a light. A scene with more
// reads its lights from the SSBO.
inline constexpr int maxUniformBlockLights = 16384 / 48;

struct LightingInputs {
  graph::Texture depth, normals, albedo, specular;
  graph::Texture ao;  // optional: invalid means no AO (and the AO passes get culled)
  glm::mat4 projection{1.0f};
  render::SceneLights lights;
  float aoIntensity = 1.0f;  // the exponent on `ao`; finite, >= 0 (ao::checkAoIntensity)
};

enum class LightCulling {
  tiled,  // light_culling.hpp's per-tile lists
  none,   // every light at every pixel
};

// How the lighting shader reads its point lights and tile lists. Every
// choice gives the same image (tested bit for bit); the defaults are the
// fast ones on llvmpipe, `baseline()` the first tiled version, which
// tests/bench/lighting/lighting_cost measures against.
struct LightingPaths {
  bool uniformBlock = true;     // the lights in a uniform block when they fit maxUniformBlockLights
  bool tileListTexture = true;  // the lists through a buffer texture when they fit its limit
  bool spotCodeOnlyForSpots = true;  // without spot lights, no cone code
  bool bottomTestedLoops = true;     // the light loops as do-whiles: no masked extra iteration
  static constexpr LightingPaths baseline() {
    return {.uniformBlock = false,
            .tileListTexture = false,
            .spotCodeOnlyForSpots = false,
            .bottomTestedLoops = false};
  }
};

struct LightingSettings {
  glm::vec3 ambient{0.15f};  // ambient radiance
  glm::vec3 skyColor{0.0f};
  bool aoOnAllTerms = false;
  bool specular = true;             // scene feature "specular"
  float minLightDistanceM = 0.01f;  // inverse-square clamp next to a light
  LightCulling lightCulling = LightCulling::tiled;
  LightCullingSettings culling;  // with LightCulling::tiled
  LightingPaths paths;
};

struct LightingOutputs {
  graph::Texture lit;  // RGBA16F, linear
  LightTiles tiles;    // the cull pass's lists (counts invalid without it)
};

struct LightingVariant {
  bool ao = false;
  bool aoOnAllTerms = false;
  bool pointLights = false;
  bool specular = false;
  bool tiledLights = false;      // with pointLights
  bool spotLights = false;       // with pointLights: the cone code
  bool lightBlock = false;       // with pointLights: a uniform block of maxUniformBlockLights
  bool tileListTexture = false;  // with tiledLights
  bool bottomTestedLoops = false;
};
gpu::ShaderProgramDesc lightingProgram(const LightingVariant& variant);
std::vector<gpu::ShaderProgramDesc> lightingShaderPrograms();

// Compiles the one variant these inputs need, uploads the point lights and,
// with LightCulling::tiled and point lights, adds the light-culling pass.
// More than maxDirectionalLights directional lights, or an AO intensity that
// is negative or not finite, is an error.
core::Result<LightingOutputs> addLightingPass(graph::RenderGraph& graph,
                                              gpu::ShaderLibrary& shaders,
                                              const LightingInputs& inputs,
                                              const LightingSettings& settings = {});

}  // namespace fovea::passes
