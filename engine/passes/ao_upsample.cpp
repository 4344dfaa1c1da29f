#include "engine/passes/ao_upsample.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/ao/view_position.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/passes/ao_input.hpp"
#include "engine/passes/ao_rate_grid.hpp"

namespace fovea::passes {

gpu::ShaderProgramDesc aoUpsampleProgram(int rate, bool blend) {
  gpu::ShaderProgramDesc program =
      gpu::fullscreenProgram("ao_upsample_rate_" + std::to_string(rate), "ao_upsample.frag",
                             {{"AO_RATE", std::to_string(rate)}});
  if (blend) {
    program.name += "_blend";
    program.defines.push_back({"BLEND", "1"});
  }
  return program;
}

core::Result<graph::Texture> addAoUpsamplePass(graph::RenderGraph& graph,
                                               gpu::ShaderLibrary& shaders,
                                               const AoUpsampleInputs& inputs,
                                               const BilateralBlurSettings& settings) {
  if (!inputs.aoInput.valid() || !inputs.tiles.codes.valid() || !inputs.tiles.lists.valid())
    return core::fail("AO upsampling needs the decoded AO input and the rate tiles");
  if (!inputs.fullRate.valid() && !inputs.halfRate.valid() && !inputs.quarterRate.valid())
    return core::fail("AO upsampling needs the AO of at least one rate");
  if (auto ok = checkAoRateGrid({.tiles = inputs.tiles, .rate = 1}, "AO upsampling"); !ok)
    return std::unexpected(ok.error());
  if (auto ok = checkBilateralBlurSettings(settings, "AO upsampling"); !ok)
    return std::unexpected(ok.error());
  if (auto p = ao::reversedZProjection(inputs.projection); !p)
    return core::prefixed(p.error(), "AO upsampling: ");
  // The draws: each rate's plain tiles, then those that blend.
  struct Draw {
    const gpu::Program* program;
    AoRateTileRuns runs;  // copied: the execute callback outlives the inputs
  };
  std::vector<Draw> draws;
  const graph::Texture* rateAo[3] = {&inputs.fullRate, &inputs.halfRate, &inputs.quarterRate};
  for (int level = 0; level < 3; ++level)
    for (bool blend : {false, true}) {
      const AoRateTileRuns& runs = blend ? inputs.tiles.blendedRuns[static_cast<std::size_t>(level)]
                                         : inputs.tiles.plainRuns[static_cast<std::size_t>(level)];
      if (runs.empty()) continue;
      if (!rateAo[level]->valid())
        return core::fail("AO upsampling: tiles of rate ", 1 << level, " but no AO of that rate");
      auto program = shaders.program(aoUpsampleProgram(1 << level, blend));
      if (!program) return std::unexpected(program.error());
      draws.push_back({*program, runs});
    }

  const float cosThreshold = static_cast<float>(
      std::cos(static_cast<double>(settings.normalThresholdDeg) * std::numbers::pi / 180.0));
  struct UpsampleData {
    graph::Texture aoInput, codes, full, half, quarter, ao;
  };
  const auto& data = graph.addPass<UpsampleData>(
      "ao upsample", graph::PassKind::aoUpsample,
      [&](graph::PassBuilder& b, UpsampleData& d) {
        d.aoInput =
            b.read(inputs.aoInput, {.format = gpu::TextureFormat::rgba32f, .outputSize = true});
        d.codes = b.read(inputs.tiles.codes, {.format = gpu::TextureFormat::r32ui});
        const graph::TextureNeeds r16f{.format = gpu::TextureFormat::r16f, .outputSize = false};
        if (inputs.fullRate.valid())
          d.full =
              b.read(inputs.fullRate, {.format = gpu::TextureFormat::r16f, .outputSize = true});
        if (inputs.halfRate.valid()) d.half = b.read(inputs.halfRate, r16f);
        if (inputs.quarterRate.valid()) d.quarter = b.read(inputs.quarterRate, r16f);
        d.ao = b.write(b.create("ao", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::r16f)));
      },
      [draws, projection = inputs.projection, settings, cosThreshold,
       tileSizePx = inputs.tiles.tileSizePx](const UpsampleData& d, graph::PassResources& r) {
        r.framebuffer({d.ao}).bind();
        glBindTextureUnit(0, r.texture(d.aoInput).id());
        glBindTextureUnit(1, r.texture(d.codes).id());
        // A rate no tile has is never read; its unit is left empty.
        glBindTextureUnit(2, d.full.valid() ? r.texture(d.full).id() : 0);
        glBindTextureUnit(3, d.half.valid() ? r.texture(d.half).id() : 0);
        glBindTextureUnit(4, d.quarter.valid() ? r.texture(d.quarter).id() : 0);
        const glm::ivec2 size = r.size(d.ao);
        for (const Draw& draw : draws) {
          const gpu::Program& program = *draw.program;
          setAoInputUniforms(program, projection, size);
          program.set("aoRateTileSizePx", tileSizePx);
          program.set("relativeDepthThreshold", settings.relativeDepthThreshold);
          program.set("normalCosThreshold", cosThreshold);
          program.use();
          drawAoRateTileRuns(r, draw.runs, 1, size, tileSizePx);
        }
      });
  return data.ao;
}

}  // namespace fovea::passes
