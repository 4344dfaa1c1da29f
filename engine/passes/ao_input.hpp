#pragma once
// The decoded AO input: the G-buffer's depth and octahedral normals decoded
// once per frame into one RGBA32F texel per pixel, (unit view normal, view z)
// with z = 0 for sky (shaders/include/ao_input.glsl). The AO estimators and
// the blur read it one fetch per sample, with no decode, divide or normalize.
//
//   graph::Texture aoInput = *passes::addAoInputPass(graph, shaders,
//                                {gbuffer.depth, gbuffer.normals, projection});
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

struct AoInputSources {
  graph::Texture depth;        // DEPTH32F, reversed-Z, infinite far plane
  graph::Texture normals;      // RG16F, octahedral view-space normals
  glm::mat4 projection{1.0f};  // scene::reversedZInfinitePerspective
};

// Fails on empty handles, a projection that is not reversed-Z infinite, or a
// shader that does not compile. The texture has the graph's output size.
core::Result<graph::Texture> addAoInputPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const AoInputSources& sources);

// The sparse projection a reader of the AO input needs (ao_input.glsl's
// uniforms) for a `size` image.
void setAoInputUniforms(const gpu::Program& program, const glm::mat4& projection, glm::ivec2 size);

std::vector<gpu::ShaderProgramDesc> aoInputShaderPrograms();

}  // namespace fovea::passes
