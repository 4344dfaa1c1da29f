#pragma once
// Normal-oriented hemisphere SSAO as a render-graph pass (shaders/ssao.frag,
// docs/ssao.md). Reads the G-buffer's depth (DEPTH32F, reversed-Z, infinite
// far plane) and octahedral view-space normals (RG16F); writes raw AO in
// R16F (1 = unoccluded), still carrying the 4 × 4 noise pattern that
// addBilateralBlurPass removes. Depth, normals and the graph output must have
// the same size.
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

struct SsaoInputs {
  graph::Texture depth;
  graph::Texture normals;
  glm::mat4 projection{1.0f};  // scene::reversedZInfinitePerspective
};

// A texture the gaze-dependent variant reads, bound at `unit` (≥ 2; 0 and 1
// are depth and normals).
struct SsaoExtraTexture {
  graph::Texture texture;
  int unit = 2;
};

struct SsaoSettings {
  float radiusM = 0.5f;
  float biasM = 0.02f;             // constant part of the bias
  float biasDepthFactor = 0.005f;  // plus this × view depth (m per m)
  int kernelSize = 32;             // ≤ 64; the first kernelSize Halton samples
  int sampleCount = 32;            // uniform per-pixel count, 1 ≤ sampleCount ≤ kernelSize
  // Hook for GD-SSAO: defines select the program variant (e.g. GAZE_DEPENDENT
  // switches shaders/include/ssao_sample_count.glsl to a per-pixel count);
  // extra textures are read by the pass and bound; setExtraUniforms runs with
  // the program in use, before the draw.
  std::vector<gpu::ShaderDefine> extraDefines;
  std::vector<SsaoExtraTexture> extraTextures;
  std::function<void(const gpu::Program&)> setExtraUniforms;
};

struct SsaoOutputs {
  graph::Texture ao;  // R16F, raw (noisy)
};

// The program variant the settings select (base: no defines).
gpu::ShaderProgramDesc ssaoProgram(const std::vector<gpu::ShaderDefine>& extraDefines = {});
// The SSAO base variant and the bilateral blur (for the shader catalogue).
std::vector<gpu::ShaderProgramDesc> ssaoShaderPrograms();

// Fails on invalid settings, a projection that is not reversed-Z infinite,
// empty input handles, or a shader that does not compile.
core::Result<SsaoOutputs> addSsaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                      const SsaoInputs& inputs, const SsaoSettings& settings);

}  // namespace fovea::passes
