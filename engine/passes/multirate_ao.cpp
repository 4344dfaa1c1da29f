#include "engine/passes/multirate_ao.hpp"

#include <bit>
#include <memory>
#include <string>

#include "engine/gpu/texture.hpp"
#include "engine/passes/ao_input.hpp"
#include "engine/passes/ao_upsample.hpp"

namespace fovea::passes {
namespace {

constexpr std::array<int, 3> kRates{foveation::kAoRateFull, foveation::kAoRateHalf,
                                    foveation::kAoRateQuarter};

core::Result<void> checkTiles(const foveation::AoRateTiles& tiles, glm::ivec2 outputSize,
                              int tileSizePx) {
  const glm::ivec2 expected = (outputSize + (tileSizePx - 1)) / tileSizePx;
  if (tiles.targetPx != outputSize || tiles.tileSizePx != tileSizePx ||
      tiles.tileCount != expected ||
      tiles.rates.size() != static_cast<std::size_t>(expected.x) * expected.y)
    return core::fail("multi-rate AO: the given tiles cover ", tiles.targetPx.x, "x",
                      tiles.targetPx.y, " px in ", tiles.tileSizePx,
                      " px tiles; the graph renders ", outputSize.x, "x", outputSize.y, " in ",
                      tileSizePx, " px tiles");
  for (std::uint8_t rate : tiles.rates)
    if (rate != 1 && rate != 2 && rate != 4)
      return core::fail("multi-rate AO: a tile has rate ", int(rate), "; expected 1, 2 or 4");
  return {};
}

}  // namespace

graph::Texture addAoRateTilesPass(graph::RenderGraph& graph, const foveation::AoRateTiles& tiles) {
  auto codes = std::make_shared<const std::vector<std::uint32_t>>(aoRateTileCodes(tiles));
  struct TilesData {
    graph::Texture tiles;
  };
  return graph
      .addPass<TilesData>(
          "ao rate tiles",
          [&](graph::PassBuilder& b, TilesData& d) {
            d.tiles = b.write(b.create("ao rate tiles", graph::TextureDesc::absolute(
                                                            gpu::TextureFormat::r32ui,
                                                            tiles.tileCount.x, tiles.tileCount.y)));
          },
          [codes](const TilesData& d, graph::PassResources& r) {
            // Rows top first, as the shaders index them (ao_rate_tiles.glsl).
            const glm::ivec2 size = r.size(d.tiles);
            glTextureSubImage2D(r.texture(d.tiles).id(), 0, 0, 0, size.x, size.y, GL_RED_INTEGER,
                                GL_UNSIGNED_INT, codes->data());
          })
      .tiles;
}

std::optional<double> multiRateAoChainMs(const gpu::FrameTimings& timings) {
  std::optional<double> sum;
  auto add = [&](const std::string& pass) {
    if (auto ms = timings.passMs(pass)) sum = sum.value_or(0.0) + *ms;
  };
  add("ao rate tiles");
  add("ao input");
  for (int rate : kRates) {
    add("ssao rate " + std::to_string(rate));
    add("ao blur rate " + std::to_string(rate));
  }
  add("ao upsample");
  return sum;
}

std::vector<gpu::ShaderProgramDesc> multiRateAoShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs;
  for (int rate : kRates) {
    programs.push_back(ssaoProgramAtRate(rate));
    programs.push_back(bilateralBlurProgramAtRate(rate));
  }
  programs.push_back(aoUpsampleProgram());
  return programs;
}

core::Result<MultiRateAoOutputs> addMultiRateAoPass(graph::RenderGraph& graph,
                                                    gpu::ShaderLibrary& shaders,
                                                    const GdSsaoInputs& inputs,
                                                    const MultiRateAoSettings& settings) {
  MultiRateAoOutputs outputs;
  const GdSsaoSettings& base = settings.ao;
  const foveation::DisplayGeometry display = inputs.display.withRenderSize(graph.outputSize());
  auto resolved = resolveAoGazeBudget(display, inputs.gaze, base);
  if (!resolved) return core::prefixed(resolved.error(), "multi-rate AO: ");
  outputs.effectiveMode = resolved->effectiveMode;
  if (outputs.effectiveMode == AoMode::off) return outputs;
  if (base.estimator != AoEstimator::hemisphere)
    return core::fail("multi-rate AO: estimator ", aoEstimatorName(base.estimator),
                      "; only the hemisphere estimator runs at multiple rates");
  if (settings.tileSizePx < 12 || settings.tileSizePx % 4 != 0)
    return core::fail("multi-rate AO: tile size ", settings.tileSizePx,
                      " px; expected a multiple of 4, at least 12");

  if (settings.tiles) {
    if (auto ok = checkTiles(*settings.tiles, graph.outputSize(), settings.tileSizePx); !ok)
      return std::unexpected(ok.error());
    outputs.rateTiles = *settings.tiles;
  } else if (resolved->budget) {
    outputs.rateTiles = foveation::classifyAoRateTiles(display, resolved->gazePx, resolved->scale,
                                                       settings.tileSizePx);
  } else {
    outputs.rateTiles = foveation::uniformAoRateTiles(graph.outputSize(), foveation::kAoRateFull,
                                                      settings.tileSizePx);
  }
  outputs.tiles = addAoRateTilesPass(graph, outputs.rateTiles);

  SsaoSettings ssao = base.ssao;
  ssao.radiusM = base.radiusM;
  ssao.kernelSize = base.foveation.maxSamples;  // as in addGdSsaoPass: one kernel
  ssao.sampleCount = base.foveation.maxSamples;
  if (resolved->budget) {
    outputs.budget = *resolved->budget;
    ssao.budget = outputs.budget;
  }

  auto aoInput = addAoInputPass(
      graph, shaders,
      {.depth = inputs.depth, .normals = inputs.normals, .projection = inputs.projection});
  if (!aoInput) return std::unexpected(aoInput.error());
  outputs.aoInput = *aoInput;
  for (std::size_t i = 0; i < kRates.size(); ++i) {
    const int rate = kRates[i];
    if (outputs.rateTiles.countTiles(rate) == 0) continue;
    const AoRateGrid grid{.tiles = outputs.tiles, .rate = rate, .tileSizePx = settings.tileSizePx};
    auto raw = addSsaoPassAtRate(
        graph, shaders, {.aoInput = *aoInput, .projection = inputs.projection}, ssao, grid);
    if (!raw) return std::unexpected(raw.error());
    outputs.raw[i] = outputs.blurred[i] = raw->ao;
    if (!base.blur) continue;
    auto blurred = addBilateralBlurPassAtRate(
        graph, shaders, {.ao = raw->ao, .aoInput = *aoInput, .projection = inputs.projection},
        base.blurSettings, grid);
    if (!blurred) return std::unexpected(blurred.error());
    outputs.blurred[i] = blurred->ao;
  }
  auto ao = addAoUpsamplePass(graph, shaders,
                              {.aoInput = *aoInput,
                               .tiles = outputs.tiles,
                               .tileSizePx = settings.tileSizePx,
                               .fullRate = outputs.blurred[0],
                               .halfRate = outputs.blurred[1],
                               .quarterRate = outputs.blurred[2],
                               .projection = inputs.projection},
                              base.blurSettings);
  if (!ao) return std::unexpected(ao.error());
  outputs.ao = *ao;
  return outputs;
}

}  // namespace fovea::passes
