#include "engine/passes/foveation_views.hpp"

#include <cmath>
#include <memory>

#include "engine/foveation/ao_rate_tiles.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "engine/passes/text_label.hpp"

namespace fovea::passes {
namespace {

using gpu::TextureFormat;
using graph::TextureDesc;

const gpu::ShaderProgramDesc countMapProgram =
    gpu::fullscreenProgram("sample_count_map", "foveation/sample_count_map.frag");
const gpu::ShaderProgramDesc heatMapProgram =
    gpu::fullscreenProgram("sample_heatmap", "foveation/sample_heatmap.frag");
const gpu::ShaderProgramDesc roiProgram =
    gpu::fullscreenProgram("roi_mask", "foveation/roi_mask.frag");
const gpu::ShaderProgramDesc rateTilesProgram =
    gpu::fullscreenProgram("ao_rate_tiles", "foveation/ao_rate_tiles.frag");
const gpu::ShaderProgramDesc overlayProgram =
    gpu::fullscreenProgram("gaze_overlay", "foveation/gaze_overlay.frag");

core::Result<void> checkBudgetSize(const graph::RenderGraph& graph,
                                   const foveation::SampleBudget& budget, const char* pass) {
  const glm::ivec2 budgetSize(std::lround(budget.halfSizePx.x * 2.0f),
                              std::lround(budget.halfSizePx.y * 2.0f));
  if (budgetSize != graph.outputSize())
    return core::fail(pass, ": the sample budget is for ", budgetSize.x, "x", budgetSize.y,
                      " pixels but the graph renders ", graph.outputSize().x, "x",
                      graph.outputSize().y, "; make it with the display at the render size");
  return {};
}

struct Single {
  graph::Texture output;
};

// One pass that creates `desc` and clears it with `clear` (glClearBuffer*).
template <class Clear>
graph::Texture addClearedTexturePass(graph::RenderGraph& graph, const char* name,
                                     const TextureDesc& desc, Clear clear) {
  return graph
      .addPass<Single>(
          name, graph::PassKind::debugView,
          [&](graph::PassBuilder& b, Single& d) { d.output = b.write(b.create(name, desc)); },
          [clear](const Single& d, graph::PassResources& r) {
            r.framebuffer({d.output}).bind();
            clear();
          })
      .output;
}

core::Result<graph::Texture> addUniformCodePass(graph::RenderGraph& graph, const char* name,
                                                const TextureDesc& desc, std::uint32_t code) {
  return addClearedTexturePass(graph, name, desc, [code] {
    const GLuint value[4] = {code, 0u, 0u, 0u};
    glClearBufferuiv(GL_COLOR, 0, value);
  });
}
struct Filter {
  graph::Texture input, output;
};

}  // namespace

std::vector<gpu::ShaderProgramDesc> foveationViewShaderPrograms() {
  return {countMapProgram,  heatMapProgram, roiProgram,
          rateTilesProgram, overlayProgram, textLabelProgram()};
}

core::Result<graph::Texture> addSampleCountMapPass(graph::RenderGraph& graph,
                                                   gpu::ShaderLibrary& shaders,
                                                   const foveation::SampleBudget& budget) {
  if (auto ok = checkBudgetSize(graph, budget, "sample count map"); !ok)
    return std::unexpected(ok.error());
  auto program = shaders.program(countMapProgram);
  if (!program) return std::unexpected(program.error());
  return graph
      .addPass<Single>(
          "sample count map", graph::PassKind::debugView,
          [](graph::PassBuilder& b, Single& d) {
            d.output =
                b.write(b.create("sample counts", TextureDesc::sameAsOutput(TextureFormat::r32ui)));
          },
          [program = *program, budget](const Single& d, graph::PassResources& r) {
            r.framebuffer({d.output}).bind();
            setFoveationUniforms(*program, budget);
            program->set("tileOriginPx", glm::ivec2(0));
            program->set("tileHeightPx", static_cast<float>(r.size(d.output).y));
            program->use();
            r.drawFullscreenTriangle();
          })
      .output;
}

core::Result<graph::Texture> addSampleHeatMapPass(graph::RenderGraph& graph,
                                                  gpu::ShaderLibrary& shaders,
                                                  graph::Texture sampleCounts, int minSamples,
                                                  int maxSamples) {
  auto program = shaders.program(heatMapProgram);
  if (!program) return std::unexpected(program.error());
  return graph
      .addPass<Filter>(
          "sample heat map", graph::PassKind::debugView,
          [&](graph::PassBuilder& b, Filter& d) {
            d.input = b.read(sampleCounts, {.format = TextureFormat::r32ui, .outputSize = true});
            d.output = b.write(
                b.create("sample heat map", TextureDesc::sameAsOutput(TextureFormat::rgba8)));
          },
          [program = *program, minSamples, maxSamples](const Filter& d, graph::PassResources& r) {
            r.framebuffer({d.output}).bind();
            glBindTextureUnit(0, r.texture(d.input).id());
            program->set("minSamples", minSamples);
            program->set("maxSamples", maxSamples);
            program->use();
            r.drawFullscreenTriangle();
          })
      .output;
}

core::Result<graph::Texture> addRoiMaskPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const foveation::SampleBudget& budget) {
  if (auto ok = checkBudgetSize(graph, budget, "roi mask"); !ok) return std::unexpected(ok.error());
  auto program = shaders.program(roiProgram);
  if (!program) return std::unexpected(program.error());
  return graph
      .addPass<Single>(
          "roi mask", graph::PassKind::debugView,
          [](graph::PassBuilder& b, Single& d) {
            d.output =
                b.write(b.create("roi mask", TextureDesc::sameAsOutput(TextureFormat::rgba8)));
          },
          [program = *program, budget](const Single& d, graph::PassResources& r) {
            r.framebuffer({d.output}).bind();
            setFoveationUniforms(*program, budget);
            program->set("heightPx", static_cast<float>(r.size(d.output).y));
            program->use();
            r.drawFullscreenTriangle();
          })
      .output;
}

core::Result<graph::Texture> addAoRateTileViewPass(graph::RenderGraph& graph,
                                                   gpu::ShaderLibrary& shaders,
                                                   graph::Texture rateTiles, int tileSizePx) {
  auto program = shaders.program(rateTilesProgram);
  if (!program) return std::unexpected(program.error());
  return graph
      .addPass<Filter>(
          "ao rate view", graph::PassKind::debugView,
          [&](graph::PassBuilder& b, Filter& d) {
            d.input = b.read(rateTiles, {.format = TextureFormat::r32ui, .outputSize = false});
            d.output =
                b.write(b.create("ao rate view", TextureDesc::sameAsOutput(TextureFormat::rgba8)));
          },
          [program = *program, tileSizePx](const Filter& d, graph::PassResources& r) {
            r.framebuffer({d.output}).bind();
            glBindTextureUnit(0, r.texture(d.input).id());
            program->set("heightPx", r.size(d.output).y);
            program->set("aoRateTileSizePx", tileSizePx);
            program->use();
            r.drawFullscreenTriangle();
          })
      .output;
}

core::Result<graph::Texture> addUniformSampleCountPass(graph::RenderGraph& graph, int samples) {
  if (samples < 0) return core::fail("uniform sample count ", samples, ": expected >= 0");
  return addUniformCodePass(graph, "uniform sample counts",
                            TextureDesc::sameAsOutput(TextureFormat::r32ui),
                            static_cast<std::uint32_t>(samples));
}

core::Result<graph::Texture> addUniformRateTilesPass(graph::RenderGraph& graph, int rate) {
  if (rate != foveation::kAoRateFull && rate != foveation::kAoRateHalf &&
      rate != foveation::kAoRateQuarter)
    return core::fail("uniform AO rate ", rate, ": expected 1, 2 or 4");
  // One tile; the view clamps every pixel's tile into it.
  const auto tile = foveation::uniformAoRateTiles(glm::ivec2(foveation::kAoRateTileSizePx), rate);
  return addUniformCodePass(graph, "uniform rate tiles",
                            TextureDesc::absolute(TextureFormat::r32ui, 1, 1),
                            foveation::aoRateTileCodes(tile).at(0));
}

core::Result<graph::Texture> addUniformColourPass(graph::RenderGraph& graph, glm::vec4 colour) {
  return addClearedTexturePass(graph, "uniform colour",
                               TextureDesc::sameAsOutput(TextureFormat::rgba8),
                               [colour] { glClearBufferfv(GL_COLOR, 0, &colour.x); });
}

core::Result<graph::Texture> addGazeOverlayPass(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders, graph::Texture image,
                                                glm::dvec2 gazePx) {
  auto program = shaders.program(overlayProgram);
  if (!program) return std::unexpected(program.error());
  // A NaN gaze draws no ring; a far one stays finite in float.
  const std::optional<glm::dvec2> shownPx =
      foveation::renderableGazePx(gazePx, glm::dvec2(graph.outputSize()) * 0.5);
  if (!shownPx) return image;
  return graph
      .addPass<Filter>(
          "gaze overlay", graph::PassKind::debugView,
          [&](graph::PassBuilder& b, Filter& d) {
            d.input = b.read(image, {.outputSize = true});
            d.output =
                b.write(b.create("with gaze", TextureDesc::sameAsOutput(TextureFormat::rgba8)));
          },
          [program = *program, gazePx = *shownPx](const Filter& d, graph::PassResources& r) {
            r.framebuffer({d.output}).bind();
            glBindTextureUnit(0, r.texture(d.input).id());
            const glm::ivec2 size = r.size(d.output);
            program->set("gazePx", glm::vec2(gazePx));
            program->set("heightPx", static_cast<float>(size.y));
            program->set("ringRadiusPx", std::max(6.0f, 0.015f * static_cast<float>(size.y)));
            program->use();
            r.drawFullscreenTriangle();
          })
      .output;
}

}  // namespace fovea::passes
