#pragma once
// For engines that embed GD-SSAO: brings the host's own depth and normal
// textures into the conventions fovea's SSAO reads, inside the render graph.
//
// What GD-SSAO needs (engine/passes/gd_ssao.hpp):
//  - depth: DEPTH32F, reversed Z with an infinite far plane, depth = near /
//    (−z_view). A host with standard depth (GL: NDC z in [−1, 1], or a
//    [0, 1] clip range) gives its near and far planes and gets it converted;
//  - normals: view-space unit normals, octahedral in RG16F. A host with
//    RGBA8 normals biased as n·0.5+0.5, or float normals, in view or world
//    space (then give worldToView), gets them converted;
//  - the projection: fovea's reversed-Z infinite matrix with the host's
//    x/y scale and offsets and near plane (made here from the host's matrix);
//  - the gaze in render pixels, origin top-left, and the display geometry.
// Textures already in fovea's conventions pass through without a pass.
#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

enum class HostDepth { standardGl, zeroToOne, reversedInfinite };
enum class HostNormals { octahedralView, biasedUnorm, floatVector };

struct HostGBuffer {
  graph::Texture depth;  // sampled as a float texture (depth formats are fine)
  graph::Texture normals;
  HostDepth depthConvention = HostDepth::standardGl;
  HostNormals normalEncoding = HostNormals::biasedUnorm;
  glm::mat4 hostProjection{1.0f};  // the host's perspective matrix
  float nearM = 0.1f;
  float farM = 1000.0f;         // ignored for reversedInfinite
  glm::mat3 worldToView{1.0f};  // identity when the normals are in view space
};

struct ImportedGBuffer {
  graph::Texture depth;    // DEPTH32F reversed-Z infinite
  graph::Texture normals;  // RG16F octahedral, view space
  glm::mat4 projection{1.0f};
};

std::vector<gpu::ShaderProgramDesc> hostGBufferShaderPrograms();

// The reversed-Z infinite projection with the host matrix's x/y terms.
glm::mat4 reversedInfiniteFromHost(const glm::mat4& hostProjection, float nearM);

core::Result<ImportedGBuffer> importHostGBuffer(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders,
                                                const HostGBuffer& host);

}  // namespace fovea::passes
