#include "engine/passes/ssao.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <span>
#include <string>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/ao/view_position.hpp"
#include "engine/core/log.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/passes/ao_input.hpp"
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
  if (s.budget && (s.budget->minSamples < 1 || s.budget->minSamples > s.budget->maxSamples ||
                   s.budget->maxSamples > foveation::kMaxThresholds))
    return core::fail("SSAO sample budget [", s.budget->minSamples, ", ", s.budget->maxSamples,
                      "] is not a range within [1, ", foveation::kMaxThresholds, "]");
  return {};
}

// What the execute callback needs, shared so the lambda stays copyable.
struct SsaoState {
  const gpu::Program* program = nullptr;
  std::vector<glm::vec3> kernel;
  ao::SsaoNoise noise{};
  glm::mat4 projection{1.0f};
  glm::ivec2 size{0};
  SsaoSettings settings;
  foveation::SampleBudget budget;
  std::optional<AoFrameReduction> reduction;
};

void uploadUniforms(const SsaoState& s) {
  const gpu::Program& p = *s.program;
  glProgramUniform3fv(p.id(), p.uniformLocation("ssaoKernel"),
                      static_cast<GLsizei>(s.kernel.size()), &s.kernel[0].x);
  glProgramUniform2fv(p.id(), p.uniformLocation("ssaoNoise"), 16, &s.noise[0].x);
  p.set("ssaoKernelSize", s.settings.kernelSize);
  setAoInputUniforms(p, s.projection, s.size);
  setFoveationUniforms(p, s.budget);
  p.set("radiusM", s.settings.radiusM);
  p.set("biasM", s.settings.biasM);
  p.set("biasDepthFactor", s.settings.biasDepthFactor);
  p.set("ssaoFrameIndex", s.settings.frameIndex);
  p.set("ssaoFrameRotation", ssaoFrameRotation(s.settings.frameIndex));
  if (s.reduction) setAoFrameReductionUniforms(p, *s.reduction);
}

}  // namespace

glm::vec2 ssaoFrameRotation(unsigned frameIndex) {
  // In double: f reaches 2^32, and the angle must stay exact to ~1e-6 rad.
  const double goldenAngle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double angle =
      std::fmod(static_cast<double>(frameIndex) * goldenAngle, 2.0 * std::numbers::pi);
  return {static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle))};
}

gpu::ShaderProgramDesc ssaoProgram() { return gpu::fullscreenProgram("ssao", "ssao.frag"); }

gpu::ShaderProgramDesc ssaoFrameReductionProgram(int rate) {
  return withAoFrameReduction(rate > 0 ? ssaoProgramAtRate(rate) : ssaoProgram());
}

std::vector<gpu::ShaderProgramDesc> ssaoShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs = aoInputShaderPrograms();
  programs.push_back(ssaoProgram());
  programs.push_back(ssaoFrameReductionProgram());
  for (const auto& blur : bilateralBlurShaderPrograms()) programs.push_back(blur);
  return programs;
}

void setFoveationUniforms(const gpu::Program& program, const foveation::SampleBudget& budget) {
  program.set("foveaCmPerPx", budget.cmPerPx);
  program.set("foveaHalfSizePx", budget.halfSizePx);
  program.set("foveaDistanceCm", budget.distanceCm);
  program.set("foveaGazeCm", budget.gazeCm);
  program.set("foveaMinSamples", budget.minSamples);
  program.set("foveaMaxSamples", budget.maxSamples);
  program.set("foveaScale", static_cast<float>(budget.scale));
  program.set("foveaDisplayLimitCpd", static_cast<float>(budget.displayLimitCpd));
  program.set("foveaTan2Thresholds[0]", std::span<const float>(budget.tan2Thresholds));
}

namespace {

core::Result<SsaoOutputs> addSsaoPassOnGrid(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const SsaoInputs& inputs, const SsaoSettings& settings,
                                            const std::optional<AoRateGrid>& grid) {
  if (!inputs.aoInput.valid()) return core::fail("SSAO needs the decoded AO input texture");
  if (grid)
    if (auto ok = checkAoRateGrid(*grid, "multi-rate SSAO"); !ok)
      return std::unexpected(ok.error());
  if (auto ok = checkSettings(settings); !ok) return core::prefixed(ok.error(), "");
  if (auto p = ao::reversedZProjection(inputs.projection); !p)
    return core::prefixed(p.error(), "SSAO: ");
  if (inputs.reduction)
    if (auto ok = checkAoFrameReduction(*inputs.reduction, "SSAO"); !ok)
      return std::unexpected(ok.error());
  auto program =
      shaders.program(inputs.reduction ? ssaoFrameReductionProgram(grid ? grid->rate : 0)
                                       : (grid ? ssaoProgramAtRate(grid->rate) : ssaoProgram()));
  if (!program) return std::unexpected(program.error());

  auto state = std::make_shared<SsaoState>();
  state->program = *program;
  state->kernel = *ao::ssaoKernel(settings.kernelSize);  // size checked above
  state->noise = ao::ssaoRotationNoise();
  state->projection = inputs.projection;
  state->size = graph.outputSize();
  state->settings = settings;
  state->budget =
      settings.budget ? *settings.budget : foveation::uniformSampleBudget(settings.sampleCount);
  state->reduction = inputs.reduction;

  struct SsaoData {
    graph::Texture aoInput, historyCount, ao;
  };
  const std::string suffix = aoRateSuffix(grid);
  const auto& data = graph.addPass<SsaoData>(
      "ssao" + suffix, graph::PassKind::aoEstimator,
      [&](graph::PassBuilder& b, SsaoData& d) {
        // The input is read texel for texel; the AO is sized as the output
        // (or its rate's grid).
        d.aoInput =
            b.read(inputs.aoInput, {.format = gpu::TextureFormat::rgba32f, .outputSize = true});
        if (inputs.reduction)
          d.historyCount = b.read(inputs.reduction->historyCount,
                                  {.format = gpu::TextureFormat::r16f, .outputSize = true});
        d.ao = b.write(b.create("ao raw" + suffix, aoRawTextureDesc(graph.outputSize(), grid)));
      },
      [state, grid](const SsaoData& d, graph::PassResources& r) {
        r.framebuffer({d.ao}).bind();
        glBindTextureUnit(0, r.texture(d.aoInput).id());
        if (d.historyCount.valid()) glBindTextureUnit(1, r.texture(d.historyCount).id());
        uploadUniforms(*state);
        state->program->use();
        drawAoOnGrid(r, grid, state->size);
      });
  return SsaoOutputs{data.ao};
}

}  // namespace

gpu::ShaderProgramDesc ssaoProgramAtRate(int rate) {
  return gpu::fullscreenProgram("ssao_rate_" + std::to_string(rate), "ssao.frag",
                                {{"AO_RATE", std::to_string(rate)}});
}

core::Result<SsaoOutputs> addSsaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                      const SsaoInputs& inputs, const SsaoSettings& settings) {
  return addSsaoPassOnGrid(graph, shaders, inputs, settings, std::nullopt);
}

core::Result<SsaoOutputs> addSsaoPassAtRate(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const SsaoInputs& inputs, const SsaoSettings& settings,
                                            const AoRateGrid& grid) {
  return addSsaoPassOnGrid(graph, shaders, inputs, settings, grid);
}

}  // namespace fovea::passes
