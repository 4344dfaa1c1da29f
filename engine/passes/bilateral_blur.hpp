#pragma once
// The depth- and normal-aware 4 × 4 blur that removes SSAO's noise pattern
// without halos across depth edges (shaders/bilateral_blur.comp, docs/ssao.md).
// It reads the decoded AO input (passes/ao_input.hpp): one RGBA32F texel per
// neighbour instead of a depth and an octahedral normal to decode.
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/ao_rate_grid.hpp"

namespace fovea::passes {

struct BilateralBlurInputs {
  graph::Texture ao;           // R16F raw AO (addSsaoPass)
  graph::Texture aoInput;      // RGBA32F decoded AO input (addAoInputPass)
  glm::mat4 projection{1.0f};  // the projection the AO input was decoded with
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

// The thresholds' checks (the AO upsampling uses the same); `pass` names
// the pass in the message.
core::Result<void> checkBilateralBlurSettings(const BilateralBlurSettings& settings,
                                              std::string_view pass);

core::Result<BilateralBlurOutputs> addBilateralBlurPass(graph::RenderGraph& graph,
                                                        gpu::ShaderLibrary& shaders,
                                                        const BilateralBlurInputs& inputs,
                                                        const BilateralBlurSettings& settings = {});

// Multi-rate AO (passes/multirate_ao.hpp): the same blur on one rate's grid
// (inputs.ao from addSsaoPassAtRate with the same grid; the AO input at the
// render size), each sample with its render pixel's depth and normal, over
// the blocks whose samples the tiles compute at that rate (the others are
// left unwritten). Named "ao blur rate N"; its output "ao rate N".
gpu::ShaderProgramDesc bilateralBlurProgramAtRate(int rate, int tileSizePx = 16);
core::Result<BilateralBlurOutputs> addBilateralBlurPassAtRate(graph::RenderGraph& graph,
                                                              gpu::ShaderLibrary& shaders,
                                                              const BilateralBlurInputs& inputs,
                                                              const BilateralBlurSettings& settings,
                                                              const AoRateGrid& grid);

}  // namespace fovea::passes
