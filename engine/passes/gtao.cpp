#include "engine/passes/gtao.hpp"

#include <cmath>
#include <memory>
#include <string>

#include "engine/ao/gtao_work.hpp"
#include "engine/ao/view_position.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/passes/ao_input.hpp"
#include "engine/passes/ssao.hpp"

namespace fovea::passes {
namespace {

core::Result<void> checkSettings(const GtaoSettings& s) {
  if (!(s.radiusM > 0.0f) || !std::isfinite(s.radiusM))
    return core::fail("GTAO radius ", s.radiusM, " m is not a positive finite number");
  if (!(s.falloffFraction >= 0.0f && s.falloffFraction <= 2.0f))
    return core::fail("GTAO falloff fraction ", s.falloffFraction, " is outside [0, 2]");
  if (!(s.thicknessBlend >= 0.0f && s.thicknessBlend < 1.0f))
    return core::fail("GTAO thickness blend ", s.thicknessBlend, " is outside [0, 1)");
  if (!(s.thicknessM >= 0.0f) || std::isinf(s.thicknessM))
    return core::fail("GTAO thickness ", s.thicknessM, " m is not a finite number >= 0");
  if (s.sampleCount < 1 || s.sampleCount > ao::gtaoMaxSamples)
    return core::fail("GTAO sample count ", s.sampleCount, " is outside [1, ", ao::gtaoMaxSamples,
                      "]");
  if (s.budget && (s.budget->minSamples < 1 || s.budget->minSamples > s.budget->maxSamples ||
                   s.budget->maxSamples > ao::gtaoMaxSamples))
    return core::fail("GTAO sample budget [", s.budget->minSamples, ", ", s.budget->maxSamples,
                      "] is not a range within [1, ", ao::gtaoMaxSamples, "]");
  return {};
}

struct GtaoState {
  const gpu::Program* program = nullptr;
  glm::mat4 projection{1.0f};
  glm::ivec2 size{0};
  GtaoSettings settings;
  foveation::SampleBudget budget;
  std::optional<AoFrameReduction> reduction;
};

void uploadUniforms(const GtaoState& s) {
  const gpu::Program& p = *s.program;
  setAoInputUniforms(p, s.projection, s.size);
  setFoveationUniforms(p, s.budget);
  const GtaoSettings& g = s.settings;
  p.set("radiusM", g.radiusM);
  p.set("falloffEndM", (1.0f + 0.5f * g.falloffFraction) * g.radiusM);
  // A hard cut-off as the limit of a steep ramp: weight 1 below R, 0 from R.
  p.set("falloffInvWidthM",
        g.falloffFraction > 0.0f ? 1.0f / (g.falloffFraction * g.radiusM) : 1e30f);
  p.set("thicknessBlend", s.settings.thicknessBlend);
  p.set("thicknessM", s.settings.thicknessM);
  glProgramUniform1ui(p.id(), p.uniformLocation("frameIndex"), s.settings.frameIndex);
  if (s.reduction) setAoFrameReductionUniforms(p, *s.reduction);
}

}  // namespace

gpu::ShaderProgramDesc gtaoProgram() { return gpu::fullscreenProgram("gtao", "gtao.frag"); }

gpu::ShaderProgramDesc gtaoProgramAtRate(int rate) {
  return gpu::fullscreenProgram("gtao_rate_" + std::to_string(rate), "gtao.frag",
                                {{"AO_RATE", std::to_string(rate)}});
}

std::vector<gpu::ShaderProgramDesc> gtaoShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs{gtaoProgram(), withAoFrameReduction(gtaoProgram())};
  for (int rate : {1, 2, 4}) {
    programs.push_back(gtaoProgramAtRate(rate));
    programs.push_back(withAoFrameReduction(gtaoProgramAtRate(rate)));
  }
  return programs;
}

namespace {

core::Result<GtaoOutputs> addGtaoPassOnGrid(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const GtaoInputs& inputs, const GtaoSettings& settings,
                                            const std::optional<AoRateGrid>& grid) {
  if (!inputs.aoInput.valid()) return core::fail("GTAO needs the decoded AO input texture");
  if (grid)
    if (auto ok = checkAoRateGrid(*grid, "multi-rate GTAO"); !ok)
      return std::unexpected(ok.error());
  if (auto ok = checkSettings(settings); !ok) return std::unexpected(ok.error());
  if (auto p = ao::reversedZProjection(inputs.projection); !p)
    return core::prefixed(p.error(), "GTAO: ");
  if (inputs.reduction)
    if (auto ok = checkAoFrameReduction(*inputs.reduction, "GTAO"); !ok)
      return std::unexpected(ok.error());
  gpu::ShaderProgramDesc variant = grid ? gtaoProgramAtRate(grid->rate) : gtaoProgram();
  if (inputs.reduction) variant = withAoFrameReduction(std::move(variant));
  auto program = shaders.program(variant);
  if (!program) return std::unexpected(program.error());

  auto state = std::make_shared<GtaoState>();
  state->program = *program;
  state->projection = inputs.projection;
  state->size = graph.outputSize();
  state->settings = settings;
  state->budget =
      settings.budget ? *settings.budget : foveation::uniformSampleBudget(settings.sampleCount);
  state->reduction = inputs.reduction;

  struct GtaoData {
    graph::Texture aoInput, historyCount, ao;
  };
  const std::string suffix = aoRateSuffix(grid);
  const auto& data = graph.addPass<GtaoData>(
      "gtao" + suffix, graph::PassKind::aoEstimator,
      [&](graph::PassBuilder& b, GtaoData& d) {
        d.aoInput =
            b.read(inputs.aoInput, {.format = gpu::TextureFormat::rgba32f, .outputSize = true});
        if (inputs.reduction)
          d.historyCount = b.read(inputs.reduction->historyCount,
                                  {.format = gpu::TextureFormat::r16f, .outputSize = true});
        d.ao = b.write(b.create("ao raw" + suffix, aoRawTextureDesc(graph.outputSize(), grid)));
      },
      [state, grid](const GtaoData& d, graph::PassResources& r) {
        r.framebuffer({d.ao}).bind();
        glBindTextureUnit(0, r.texture(d.aoInput).id());
        if (d.historyCount.valid()) glBindTextureUnit(1, r.texture(d.historyCount).id());
        uploadUniforms(*state);
        state->program->use();
        drawAoOnGrid(r, grid, state->size);
      });
  return GtaoOutputs{data.ao};
}

}  // namespace

core::Result<GtaoOutputs> addGtaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                      const GtaoInputs& inputs, const GtaoSettings& settings) {
  return addGtaoPassOnGrid(graph, shaders, inputs, settings, std::nullopt);
}

core::Result<GtaoOutputs> addGtaoPassAtRate(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const GtaoInputs& inputs, const GtaoSettings& settings,
                                            const AoRateGrid& grid) {
  return addGtaoPassOnGrid(graph, shaders, inputs, settings, grid);
}

}  // namespace fovea::passes
