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
// It draws a render::DrawList (engine/render/collect_draws.hpp culls the
// World's meshes against the view frustum and uploads them). Textured and
// untextured materials are two shader variants; only the ones the draws use
// are compiled.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/render/draw_list.hpp"

namespace fovea::passes {

// Largest shininess the specular target's alpha encodes (log2 = 11).
inline constexpr float gbufferMaxShininessLog2 = 11.0f;

struct GBufferInputs {
  // Culled, sorted and uploaded by render::uploadDraws; the meshes and
  // textures it points to outlive the frame's graph (the pass draws from them
  // when it executes).
  const render::DrawList& draws;
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};  // scene::reversedZInfinitePerspective
};

// Which colour targets besides depth and normals the pass writes.
enum class GBufferTargets {
  all,         // normals, albedo, specular
  noSpecular,  // normals, albedo (lighting without its specular term, the albedo view)
  geometry,    // normals only: depth and normals are all an AO-only frame reads
};

struct GBufferSettings {
  bool cullBackFaces = true;  // glTF's default (doubleSided false); off: two-sided, normals flipped
  GBufferTargets targets = GBufferTargets::all;
};

struct GBufferOutputs {
  graph::Texture depth;
  graph::Texture normals;
  graph::Texture albedo;    // invalid with GBufferTargets::geometry
  graph::Texture specular;  // invalid unless GBufferTargets::all
  std::size_t drawCount = 0;
  std::size_t culledCount = 0;
};

// Every variant the pass can ask for (for the shader catalogue).
std::vector<gpu::ShaderProgramDesc> gbufferShaderPrograms();

// Compiles the variants the draws need (errors name the shader). The pass
// itself runs when the graph executes.
core::Result<GBufferOutputs> addGBufferPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const GBufferInputs& inputs,
                                            const GBufferSettings& settings = {});

}  // namespace fovea::passes
