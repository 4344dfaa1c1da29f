#include "engine/passes/ssao.hpp"

#include <cmath>
#include <memory>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/ao/view_position.hpp"
#include "engine/core/log.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/passes/bilateral_blur.hpp"

namespace fovea::passes {
namespace {

core::Result<void> checkSettings(const SsaoSettings& s) {
  if (!(s.radiusM > 0.0f) || !std::isfinite(s.radiusM))
    return core::fail("SSAO radius ", s.radiusM, " m is not a positive finite number");
  if (!(s.biasM >= 0.0f) || !std::isfinite(s.biasM) || !(s.biasDepthFactor >= 0.0f) ||
      !std::isfinite(s.biasDepthFactor))
    return core::fail("SSAO bias ", s.biasM, " m + ", s.biasDepthFactor,
                      " x depth must be finite and non-negative");
  if (s.kernelSize < 1 || s.kernelSize > ao::maxSsaoKernelSize)
    return core::fail("SSAO kernel size ", s.kernelSize, " is outside [1, ", ao::maxSsaoKernelSize,
                      "]");
  if (s.sampleCount < 1 || s.sampleCount > s.kernelSize)
    return core::fail("SSAO sample count ", s.sampleCount, " is outside [1, kernel size ",
                      s.kernelSize, "]");
  for (const SsaoExtraTexture& extra : s.extraTextures)
    if (!extra.texture.valid() || extra.unit < 2)
      return core::fail("SSAO extra texture at unit ", extra.unit,
                        " is empty or uses unit 0 or 1 (depth and normals)");
  return {};
}

// What the execute callback needs, shared so the lambda stays copyable.
struct SsaoState {
  const gpu::Program* program = nullptr;
  std::vector<glm::vec3> kernel;
  ao::SsaoNoise noise{};
  glm::mat4 projection{1.0f};
  SsaoSettings settings;
};

void uploadUniforms(const SsaoState& s) {
  const gpu::Program& p = *s.program;
  glProgramUniform3fv(p.id(), p.uniformLocation("ssaoKernel"),
                      static_cast<GLsizei>(s.kernel.size()), &s.kernel[0].x);
  glProgramUniform2fv(p.id(), p.uniformLocation("ssaoNoise"), 16, &s.noise[0].x);
  p.set("ssaoKernelSize", s.settings.kernelSize);
  p.set("ssaoUniformSampleCount", s.settings.sampleCount);
  p.set("projection", s.projection);
  p.set("radiusM", s.settings.radiusM);
  p.set("biasM", s.settings.biasM);
  p.set("biasDepthFactor", s.settings.biasDepthFactor);
}

}  // namespace

gpu::ShaderProgramDesc ssaoProgram(const std::vector<gpu::ShaderDefine>& extraDefines) {
  return gpu::fullscreenProgram("ssao", "ssao.frag", extraDefines);
}

std::vector<gpu::ShaderProgramDesc> ssaoShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs{ssaoProgram()};
  for (const auto& blur : bilateralBlurShaderPrograms()) programs.push_back(blur);
  return programs;
}

core::Result<SsaoOutputs> addSsaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                      const SsaoInputs& inputs, const SsaoSettings& settings) {
  if (!inputs.depth.valid() || !inputs.normals.valid())
    return core::fail("SSAO needs depth and normal textures");
  if (auto ok = checkSettings(settings); !ok) return core::prefixed(ok.error(), "");
  if (auto p = ao::reversedZProjection(inputs.projection); !p)
    return core::prefixed(p.error(), "SSAO: ");
  auto program = shaders.program(ssaoProgram(settings.extraDefines));
  if (!program) return std::unexpected(program.error());

  auto state = std::make_shared<SsaoState>();
  state->program = *program;
  state->kernel = *ao::ssaoKernel(settings.kernelSize);  // size checked above
  state->noise = ao::ssaoRotationNoise();
  state->projection = inputs.projection;
  state->settings = settings;

  struct SsaoData {
    graph::Texture depth, normals, ao;
    std::vector<SsaoExtraTexture> extras;
  };
  const auto& data = graph.addPass<SsaoData>(
      "ssao",
      [&](graph::PassBuilder& b, SsaoData& d) {
        // The AO is sized as the output and samples depth and normals texel for texel.
        d.depth =
            b.read(inputs.depth, {.format = gpu::TextureFormat::depth32f, .outputSize = true});
        d.normals =
            b.read(inputs.normals, {.format = gpu::TextureFormat::rg16f, .outputSize = true});
        for (const SsaoExtraTexture& extra : settings.extraTextures)
          d.extras.push_back({b.read(extra.texture), extra.unit});
        d.ao =
            b.write(b.create("ao raw", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::r16f)));
      },
      [state](const SsaoData& d, graph::PassResources& r) {
        r.framebuffer({d.ao}).bind();
        glBindTextureUnit(0, r.texture(d.depth).id());
        glBindTextureUnit(1, r.texture(d.normals).id());
        for (const SsaoExtraTexture& extra : d.extras)
          glBindTextureUnit(static_cast<GLuint>(extra.unit), r.texture(extra.texture).id());
        uploadUniforms(*state);
        state->program->use();
        if (state->settings.setExtraUniforms) state->settings.setExtraUniforms(*state->program);
        r.drawFullscreenTriangle();
      });
  return SsaoOutputs{data.ao};
}

}  // namespace fovea::passes
