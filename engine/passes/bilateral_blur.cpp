#include "engine/passes/bilateral_blur.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "engine/ao/view_position.hpp"
#include "engine/gpu/compute.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

// Pixels per invocation and invocations per work group, chosen by
// measurement on llvmpipe (tests/bench/blur_cost, docs/ssao.md).
constexpr glm::ivec2 blockSize{4, 4};
constexpr glm::ivec2 groupSize{8, 8};

const gpu::ShaderProgramDesc blurProgram{
    .name = "bilateral_blur",
    .computePath = "bilateral_blur.comp",
    .defines = {{"BLOCK_WIDTH", std::to_string(blockSize.x)},
                {"BLOCK_HEIGHT", std::to_string(blockSize.y)},
                {"GROUP_WIDTH", std::to_string(groupSize.x)},
                {"GROUP_HEIGHT", std::to_string(groupSize.y)}}};

// At a rate: one 4 × 4 block of a listed tile per invocation (a tile has
// (tile size / 4·rate)² of them; checkAoRateGrid: the size is a multiple of
// 16), in work groups of 16 invocations, filled with several tiles at half
// and quarter rate (llvmpipe runs 8 invocations at once: a group of 4 or 1
// would leave lanes idle).
constexpr int kRateGroupInvocations = 16;

int blocksPerTile(int rate, int tileSizePx) {
  const int side = tileSizePx / (rate * blockSize.x);
  return side * side;
}

gpu::ShaderProgramDesc blurProgramFor(std::optional<int> rate, int tileSizePx) {
  gpu::ShaderProgramDesc program = blurProgram;
  if (rate) {
    program.name += "_rate_" + std::to_string(*rate);
    program.defines = {{"BLOCK_WIDTH", std::to_string(blockSize.x)},
                       {"BLOCK_HEIGHT", std::to_string(blockSize.y)},
                       {"GROUP_WIDTH", std::to_string(kRateGroupInvocations)},
                       {"GROUP_HEIGHT", "1"},
                       {"TILE_BLOCKS_SIDE", std::to_string(tileSizePx / (*rate * blockSize.x))},
                       {"AO_RATE", std::to_string(*rate)}};
  }
  return program;
}

core::Result<BilateralBlurOutputs> addBlurPassOnGrid(graph::RenderGraph& graph,
                                                     gpu::ShaderLibrary& shaders,
                                                     const BilateralBlurInputs& inputs,
                                                     const BilateralBlurSettings& settings,
                                                     const std::optional<AoRateGrid>& grid) {
  if (!inputs.ao.valid() || !inputs.aoInput.valid())
    return core::fail("bilateral blur needs the raw AO and the decoded AO input textures");
  if (grid)
    if (auto ok = checkAoRateGrid(*grid, "multi-rate blur"); !ok)
      return std::unexpected(ok.error());
  if (auto ok = checkBilateralBlurSettings(settings, "bilateral blur"); !ok)
    return std::unexpected(ok.error());
  if (auto p = ao::reversedZProjection(inputs.projection); !p)
    return core::prefixed(p.error(), "bilateral blur: ");
  auto program =
      shaders.program(grid ? blurProgramFor(grid->rate, grid->tiles.tileSizePx) : blurProgram);
  if (!program) return std::unexpected(program.error());

  const float cosThreshold = static_cast<float>(
      std::cos(static_cast<double>(settings.normalThresholdDeg) * std::numbers::pi / 180.0));
  struct BlurData {
    graph::Texture raw, aoInput, lists, ao;
  };
  const std::string suffix = grid ? " rate " + std::to_string(grid->rate) : "";
  const auto& data = graph.addPass<BlurData>(
      "ao blur" + suffix, graph::PassKind::aoBlur,
      [&](graph::PassBuilder& b, BlurData& d) {
        d.raw = b.read(inputs.ao, {.outputSize = !grid});
        d.aoInput =
            b.read(inputs.aoInput, {.format = gpu::TextureFormat::rgba32f, .outputSize = true});
        graph::TextureDesc desc = graph::TextureDesc::sameAsOutput(gpu::TextureFormat::r16f);
        if (grid) {
          d.lists = b.read(grid->tiles.lists, {.format = gpu::TextureFormat::r32ui});
          const glm::ivec2 size = aoRateGridSize(graph.outputSize(), grid->rate);
          desc = graph::TextureDesc::absolute(gpu::TextureFormat::r16f, size.x, size.y);
        }
        d.ao = b.write(b.create("ao" + suffix, desc));
      },
      [program = *program, projection = inputs.projection, settings, cosThreshold, grid](
          const BlurData& d, graph::PassResources& r) {
        const glm::ivec2 size = r.size(d.ao);
        glBindTextureUnit(0, r.texture(d.raw).id());
        glBindTextureUnit(1, r.texture(d.aoInput).id());
        gpu::bindImage(0, r.texture(d.ao), gpu::ImageAccess::write);
        program->set("projection", projection);
        program->set("relativeDepthThreshold", settings.relativeDepthThreshold);
        program->set("normalCosThreshold", cosThreshold);
        program->use();
        if (!grid) {
          gpu::dispatchCovering(size, groupSize * blockSize);
          return;
        }
        // One invocation per block of the listed tiles, in rows of at most
        // 65535 groups.
        const AoRateTileList list = grid->list();
        glBindTextureUnit(2, r.texture(d.lists).id());
        setAoRateTileListUniforms(*program, grid->tiles.tileSizePx, list);
        program->set("aoRateTileListCount", list.count);
        const long long invocations =
            static_cast<long long>(list.count) * blocksPerTile(grid->rate, grid->tiles.tileSizePx);
        const int groups =
            static_cast<int>((invocations + kRateGroupInvocations - 1) / kRateGroupInvocations);
        const int columns = std::min(groups, 65535);
        glDispatchCompute(static_cast<GLuint>(columns),
                          static_cast<GLuint>((groups + columns - 1) / columns), 1);
      });
  return BilateralBlurOutputs{data.ao};
}

}  // namespace

std::vector<gpu::ShaderProgramDesc> bilateralBlurShaderPrograms() { return {blurProgram}; }

core::Result<void> checkBilateralBlurSettings(const BilateralBlurSettings& settings,
                                              std::string_view pass) {
  if (!(settings.relativeDepthThreshold > 0.0f) || !std::isfinite(settings.relativeDepthThreshold))
    return core::fail(pass, " depth threshold ", settings.relativeDepthThreshold,
                      " is not a positive finite number");
  if (!(settings.normalThresholdDeg >= 1.0f && settings.normalThresholdDeg <= 180.0f))
    return core::fail(pass, " normal threshold ", settings.normalThresholdDeg,
                      " deg is outside [1, 180]");
  return {};
}

gpu::ShaderProgramDesc bilateralBlurProgramAtRate(int rate, int tileSizePx) {
  return blurProgramFor(rate, tileSizePx);
}

core::Result<BilateralBlurOutputs> addBilateralBlurPass(graph::RenderGraph& graph,
                                                        gpu::ShaderLibrary& shaders,
                                                        const BilateralBlurInputs& inputs,
                                                        const BilateralBlurSettings& settings) {
  return addBlurPassOnGrid(graph, shaders, inputs, settings, std::nullopt);
}

core::Result<BilateralBlurOutputs> addBilateralBlurPassAtRate(graph::RenderGraph& graph,
                                                              gpu::ShaderLibrary& shaders,
                                                              const BilateralBlurInputs& inputs,
                                                              const BilateralBlurSettings& settings,
                                                              const AoRateGrid& grid) {
  return addBlurPassOnGrid(graph, shaders, inputs, settings, grid);
}

}  // namespace fovea::passes
