#pragma once
// The G-buffer pass: draws every visible MeshRenderer of the World into
//
//   depth     DEPTH32F      reversed Z, infinite far plane: near/(−z_view),
//                           1 at the near plane, 0 for sky (cleared to 0,
//                           GL_GREATER, glClipControl(LOWER_LEFT, ZERO_TO_ONE))
//   normals   RG16F         view-space unit normal, octahedral
//                           (shaders/include/octahedral.glsl); sky: (0,0) = +Z
//   albedo    RGBA8_SRGB    diffuse colour × base-colour texture; a = 1 where
//                           geometry was drawn, 0 for sky
//   specular  RGBA8_SRGB    rgb: specular colour (sRGB-encoded for precision
//                           at the usual 0.04); a: log2(shininess) / 11, so
//                           shininess 1 … 2048 in 8 bits, 3% per step
//
// Meshes are culled on the CPU by their world bounding boxes against the
// view frustum. Textured and untextured materials are two shader variants;
// only the ones the visible draws use are compiled.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/scene/scene_handles.hpp"

namespace fovea::ecs {
class World;
}
namespace fovea::scene {
struct SceneAssets;
class GpuMeshRegistry;
}  // namespace fovea::scene

namespace fovea::passes {

class GBufferTextureRegistry;

// Largest shininess the specular target's alpha encodes (log2 = 11).
inline constexpr float gbufferMaxShininessLog2 = 11.0f;

struct GBufferDraw {
  scene::MeshHandle mesh;
  scene::MaterialHandle material;
  glm::mat4 world{1.0f};
  bool textured = false;  // the material has a base-colour texture and the mesh has UVs
};

struct GBufferDrawList {
  std::vector<GBufferDraw> draws;  // visible, untextured first, then by material
  std::size_t culled = 0;          // MeshRenderers outside the frustum
};

// The visible draws of `world` (entities with Transform + MeshRenderer;
// worldBounds as updateWorldBounds left them). `useTextures` false draws
// every material untextured.
GBufferDrawList collectGBufferDraws(ecs::World& world, const scene::SceneAssets& assets,
                                    const glm::mat4& viewProjection, bool useTextures = true);

struct GBufferInputs {
  ecs::World& world;
  const scene::SceneAssets& assets;
  // These outlive the frame's graph: the pass draws from them when it executes.
  scene::GpuMeshRegistry& meshes;
  GBufferTextureRegistry& textures;
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};  // scene::reversedZInfinitePerspective
};

struct GBufferSettings {
  bool useTextures = true;    // false: every material untextured (scene feature "textured" off)
  bool cullBackFaces = true;  // glTF's default (doubleSided false); off: two-sided, normals flipped
};

struct GBufferOutputs {
  graph::Texture depth;
  graph::Texture normals;
  graph::Texture albedo;
  graph::Texture specular;
  std::size_t drawCount = 0;
  std::size_t culledCount = 0;
};

// Every variant the pass can ask for (for the shader catalogue).
std::vector<gpu::ShaderProgramDesc> gbufferShaderPrograms();

// Collects and culls the draws, uploads their meshes and textures (once per
// scene) and compiles the variants they need; errors name the shader or
// texture. The pass itself runs when the graph executes.
core::Result<GBufferOutputs> addGBufferPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const GBufferInputs& inputs,
                                            const GBufferSettings& settings = {});

}  // namespace fovea::passes
