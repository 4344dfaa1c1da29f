#include "engine/passes/ao_upsample.hpp"

#include <cmath>
#include <numbers>

#include "engine/ao/view_position.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/passes/ao_input.hpp"
#include "engine/passes/ao_rate_grid.hpp"

namespace fovea::passes {

gpu::ShaderProgramDesc aoUpsampleProgram() {
  return gpu::fullscreenProgram("ao_upsample", "ao_upsample.frag");
}

core::Result<graph::Texture> addAoUpsamplePass(graph::RenderGraph& graph,
                                               gpu::ShaderLibrary& shaders,
                                               const AoUpsampleInputs& inputs,
                                               const BilateralBlurSettings& settings) {
  if (!inputs.aoInput.valid() || !inputs.tiles.valid())
    return core::fail("AO upsampling needs the decoded AO input and the rate tiles");
  if (!inputs.fullRate.valid() && !inputs.halfRate.valid() && !inputs.quarterRate.valid())
    return core::fail("AO upsampling needs the AO of at least one rate");
  if (auto ok = checkAoRateGrid({.tiles = inputs.tiles, .rate = 1, .tileSizePx = inputs.tileSizePx},
                                "AO upsampling");
      !ok)
    return std::unexpected(ok.error());
  if (!(settings.relativeDepthThreshold > 0.0f) || !std::isfinite(settings.relativeDepthThreshold))
    return core::fail("AO upsampling depth threshold ", settings.relativeDepthThreshold,
                      " is not a positive finite number");
  if (!(settings.normalThresholdDeg >= 1.0f && settings.normalThresholdDeg <= 180.0f))
    return core::fail("AO upsampling normal threshold ", settings.normalThresholdDeg,
                      " deg is outside [1, 180]");
  if (auto p = ao::reversedZProjection(inputs.projection); !p)
    return core::prefixed(p.error(), "AO upsampling: ");
  auto program = shaders.program(aoUpsampleProgram());
  if (!program) return std::unexpected(program.error());

  const float cosThreshold = static_cast<float>(
      std::cos(static_cast<double>(settings.normalThresholdDeg) * std::numbers::pi / 180.0));
  struct UpsampleData {
    graph::Texture aoInput, tiles, full, half, quarter, ao;
  };
  const auto& data = graph.addPass<UpsampleData>(
      "ao upsample",
      [&](graph::PassBuilder& b, UpsampleData& d) {
        d.aoInput =
            b.read(inputs.aoInput, {.format = gpu::TextureFormat::rgba32f, .outputSize = true});
        d.tiles = b.read(inputs.tiles, {.format = gpu::TextureFormat::r32ui, .outputSize = false});
        const graph::TextureNeeds r16f{.format = gpu::TextureFormat::r16f, .outputSize = false};
        if (inputs.fullRate.valid())
          d.full =
              b.read(inputs.fullRate, {.format = gpu::TextureFormat::r16f, .outputSize = true});
        if (inputs.halfRate.valid()) d.half = b.read(inputs.halfRate, r16f);
        if (inputs.quarterRate.valid()) d.quarter = b.read(inputs.quarterRate, r16f);
        d.ao = b.write(b.create("ao", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::r16f)));
      },
      [program = *program, projection = inputs.projection, settings, cosThreshold,
       tileSizePx = inputs.tileSizePx](const UpsampleData& d, graph::PassResources& r) {
        r.framebuffer({d.ao}).bind();
        glBindTextureUnit(0, r.texture(d.aoInput).id());
        glBindTextureUnit(1, r.texture(d.tiles).id());
        // A rate no tile has is never read; its unit is left empty.
        glBindTextureUnit(2, d.full.valid() ? r.texture(d.full).id() : 0);
        glBindTextureUnit(3, d.half.valid() ? r.texture(d.half).id() : 0);
        glBindTextureUnit(4, d.quarter.valid() ? r.texture(d.quarter).id() : 0);
        setAoInputUniforms(*program, projection, r.size(d.ao));
        program->set("aoRateTileSizePx", tileSizePx);
        program->set("relativeDepthThreshold", settings.relativeDepthThreshold);
        program->set("normalCosThreshold", cosThreshold);
        program->use();
        r.drawFullscreenTriangle();
      });
  return data.ao;
}

}  // namespace fovea::passes
