#pragma once
// The depth- and normal-aware 4 × 4 blur that removes SSAO's noise pattern
// without halos across depth edges (shaders/bilateral_blur.frag, docs/ssao.md).
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

struct BilateralBlurInputs {
  graph::Texture ao;       // R16F raw AO (addSsaoPass)
  graph::Texture depth;    // DEPTH32F, reversed-Z, infinite far
  graph::Texture normals;  // RG16F, octahedral
  glm::mat4 projection{1.0f};
};

struct BilateralBlurSettings {
  // A neighbour's distance from the centre's tangent plane, as a fraction of
  // the centre's view depth, at which its weight reaches 0 (scale-free).
  float relativeDepthThreshold = 0.02f;
  float normalThresholdDeg = 30.0f;  // angle between normals at which the weight reaches 0
};

struct BilateralBlurOutputs {
  graph::Texture ao;  // R16F
};

std::vector<gpu::ShaderProgramDesc> bilateralBlurShaderPrograms();

core::Result<BilateralBlurOutputs> addBilateralBlurPass(graph::RenderGraph& graph,
                                                        gpu::ShaderLibrary& shaders,
                                                        const BilateralBlurInputs& inputs,
                                                        const BilateralBlurSettings& settings = {});

}  // namespace fovea::passes
