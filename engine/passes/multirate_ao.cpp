#include "engine/passes/multirate_ao.hpp"

#include <algorithm>
#include <bit>
#include <memory>
#include <string>

#include "engine/gpu/texture.hpp"
#include "engine/passes/ao_estimator.hpp"
#include "engine/passes/ao_upsample.hpp"

namespace fovea::passes {
namespace {

constexpr std::array<int, 3> kRates{foveation::kAoRateFull, foveation::kAoRateHalf,
                                    foveation::kAoRateQuarter};

// What AoRateTileTextures holds: per rate the tiles that compute it (a list
// for the blur's work groups, runs for the SSAO's draws) and the runs of its
// own tiles without and with a finer neighbour (the upsampling's draws).
struct TileLists {
  std::vector<std::uint32_t> entries;
  std::array<AoRateTileList, 3> computed{};
  std::array<AoRateTileRuns, 3> computedRuns{}, plainRuns{}, blendedRuns{};
};

// The tiles whose code `wanted` takes, as runs along each tile row.
template <class Wanted>
AoRateTileRuns tileRuns(const foveation::AoRateTiles& tiles,
                        const std::vector<std::uint32_t>& codes, Wanted&& wanted) {
  AoRateTileRuns runs;
  for (int ty = 0; ty < tiles.tileCount.y; ++ty)
    for (int tx = 0; tx < tiles.tileCount.x; ++tx) {
      if (!wanted(codes[static_cast<std::size_t>(ty) * tiles.tileCount.x + tx])) continue;
      if (!runs.empty() && runs.back().firstTile.y == ty &&
          runs.back().firstTile.x + runs.back().count == tx) {
        ++runs.back().count;
      } else {
        runs.push_back({.firstTile = {tx, ty}, .count = 1});
      }
    }
  return runs;
}

TileLists makeTileLists(const foveation::AoRateTiles& tiles,
                        const std::vector<std::uint32_t>& codes) {
  TileLists lists;
  auto append = [&](AoRateTileList& list, auto&& wanted) {
    list.offset = static_cast<int>(lists.entries.size());
    for (int ty = 0; ty < tiles.tileCount.y; ++ty)
      for (int tx = 0; tx < tiles.tileCount.x; ++tx)
        if (wanted(codes[static_cast<std::size_t>(ty) * tiles.tileCount.x + tx]))
          lists.entries.push_back(static_cast<std::uint32_t>(tx) | static_cast<std::uint32_t>(ty)
                                                                       << 16);
    list.count = static_cast<int>(lists.entries.size()) - list.offset;
  };
  for (std::uint32_t level = 0; level < 3; ++level) {
    auto computes = [&](std::uint32_t code) { return (code & (4u << level)) != 0; };
    append(lists.computed[level], computes);
    lists.computedRuns[level] = tileRuns(tiles, codes, computes);
    // A finer neighbour: a full one (bits 8-15) or, for quarter, a half one (16-23).
    const std::uint32_t finer = level == 0 ? 0u : level == 1 ? 0xff00u : 0xffff00u;
    lists.plainRuns[level] = tileRuns(tiles, codes, [&](std::uint32_t code) {
      return (code & 3u) == level && (code & finer) == 0;
    });
    lists.blendedRuns[level] = tileRuns(tiles, codes, [&](std::uint32_t code) {
      return (code & 3u) == level && (code & finer) != 0;
    });
  }
  return lists;
}

}  // namespace

AoRateTileTextures addAoRateTilesPass(graph::RenderGraph& graph,
                                      const foveation::AoRateTiles& tiles) {
  auto codes = std::make_shared<const std::vector<std::uint32_t>>(aoRateTileCodes(tiles));
  auto lists = std::make_shared<TileLists>(makeTileLists(tiles, *codes));
  const int rows = std::max(1, static_cast<int>((lists->entries.size() + kAoRateTileListWidth - 1) /
                                                kAoRateTileListWidth));
  lists->entries.resize(static_cast<std::size_t>(rows) * kAoRateTileListWidth, 0u);
  struct TilesData {
    graph::Texture codes, lists;
  };
  const auto& data = graph.addPass<TilesData>(
      "ao rate tiles", graph::PassKind::aoRateTiles,
      [&](graph::PassBuilder& b, TilesData& d) {
        d.codes = b.write(b.create(
            "ao rate tiles", graph::TextureDesc::absolute(gpu::TextureFormat::r32ui,
                                                          tiles.tileCount.x, tiles.tileCount.y)));
        d.lists = b.write(b.create(
            "ao rate tile lists",
            graph::TextureDesc::absolute(gpu::TextureFormat::r32ui, kAoRateTileListWidth, rows)));
      },
      [codes, lists](const TilesData& d, graph::PassResources& r) {
        // Rows top first, as the shaders index them (ao_rate_tiles.glsl).
        const glm::ivec2 size = r.size(d.codes);
        glTextureSubImage2D(r.texture(d.codes).id(), 0, 0, 0, size.x, size.y, GL_RED_INTEGER,
                            GL_UNSIGNED_INT, codes->data());
        const glm::ivec2 listSize = r.size(d.lists);
        glTextureSubImage2D(r.texture(d.lists).id(), 0, 0, 0, listSize.x, listSize.y,
                            GL_RED_INTEGER, GL_UNSIGNED_INT, lists->entries.data());
      });
  return {.codes = data.codes,
          .lists = data.lists,
          .tileSizePx = tiles.tileSizePx,
          .computed = lists->computed,
          .computedRuns = lists->computedRuns,
          .plainRuns = lists->plainRuns,
          .blendedRuns = lists->blendedRuns};
}

std::vector<gpu::ShaderProgramDesc> multiRateAoShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs;
  for (int rate : kRates) {
    programs.push_back(ssaoProgramAtRate(rate));
    programs.push_back(bilateralBlurProgramAtRate(rate));
  }
  // GTAO's rate variants are in gtaoShaderPrograms, the frame reductions
  // with the temporal accumulation's.
  for (int rate : kRates)
    for (bool blend : {false, true})
      if (rate > 1 || !blend) programs.push_back(aoUpsampleProgram(rate, blend));
  return programs;
}

core::Result<AoOnRateGrids> addAoOnRateGrids(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                             const AoPlan& plan,
                                             const AoOnRateGridsInputs& inputs) {
  if (!plan.rateTiles) return core::fail("AO on rate grids: the plan has no rate tiles");
  AoOnRateGrids outputs;
  for (std::size_t i = 0; i < kRates.size(); ++i) {
    const int rate = kRates[i];
    if (plan.rateTiles->countTiles(rate) == 0) continue;
    const AoRateGrid grid{.tiles = inputs.tiles, .rate = rate};
    auto raw = addAoEstimatorPass(
        graph, shaders, plan,
        {.aoInput = inputs.aoInput, .projection = inputs.projection, .reduction = inputs.reduction},
        grid);
    if (!raw) return std::unexpected(raw.error());
    outputs.raw[i] = outputs.blurred[i] = *raw;
    if (!plan.blur) continue;
    auto blurred = addBilateralBlurPassAtRate(
        graph, shaders, {.ao = *raw, .aoInput = inputs.aoInput, .projection = inputs.projection},
        plan.blurSettings, grid);
    if (!blurred) return std::unexpected(blurred.error());
    outputs.blurred[i] = blurred->ao;
  }
  auto ao = addAoUpsamplePass(graph, shaders,
                              {.aoInput = inputs.aoInput,
                               .tiles = inputs.tiles,
                               .fullRate = outputs.blurred[0],
                               .halfRate = outputs.blurred[1],
                               .quarterRate = outputs.blurred[2],
                               .projection = inputs.projection},
                              plan.blurSettings);
  if (!ao) return std::unexpected(ao.error());
  outputs.ao = *ao;
  return outputs;
}

}  // namespace fovea::passes
