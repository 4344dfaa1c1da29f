#include "game/walk_views.hpp"

#include "engine/core/result.hpp"
#include "engine/foveation/ao_rate_tiles.hpp"
#include "engine/passes/composite.hpp"
#include "engine/passes/foveation_views.hpp"
#include "engine/passes/text_label.hpp"

namespace fovea::game {
namespace {

// Why the frame's AO was uniform: the player's choice or the gaze's fallback.
std::string uniformAoReason(const passes::DeferredFrameSettings& settings) {
  if (passes::isGazeDependent(settings.ao.mode)) return "no usable gaze, full quality";
  return "full mode";
}

std::string uniformSamplesText(const passes::DeferredFrameSettings& settings) {
  std::string text = core::concat(uniformAoReason(settings),
                                  ": n = ", settings.ao.foveation.maxSamples, " everywhere");
  if (settings.ao.rate != foveation::kAoRateFull)
    text += core::concat(" at rate ", settings.ao.rate);
  return text;
}

core::Result<ShownView> labelled(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                 core::Result<graph::Texture> image, std::string note) {
  if (!image) return std::unexpected(image.error());
  auto withLabel = passes::addTextLabelPass(graph, shaders, *image, note);
  if (!withLabel) return std::unexpected(withLabel.error());
  return ShownView{*withLabel, std::move(note)};
}

core::Result<ShownView> own(core::Result<graph::Texture> image) {
  if (!image) return std::unexpected(image.error());
  return ShownView{*image, {}};
}

}  // namespace

core::Result<ShownView> addWalkViewPasses(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                          WalkView view, const passes::DeferredFrameOutputs& frame,
                                          const passes::DeferredFrameSettings& settings) {
  if (view == WalkView::final || view == WalkView::ao) return ShownView{frame.display, {}};
  const passes::AoMode ran = frame.effectiveAo;
  if (ran == passes::AoMode::off)
    return labelled(graph, shaders, frame.display,
                    core::concat("AO off: no ", walkViewName(view), " view (M)"));
  const bool gazeBudget = passes::isGazeDependent(ran);
  const auto& foveation = settings.ao.foveation;
  switch (view) {
    case WalkView::roi:
      if (gazeBudget) return own(passes::addRoiMaskPass(graph, shaders, frame.budget));
      // Every pixel has Nmax samples: the white spot is the whole frame.
      return labelled(graph, shaders, passes::addUniformColourPass(graph, glm::vec4(1.0f)),
                      uniformSamplesText(settings));
    case WalkView::samples: {
      if (gazeBudget && frame.samples.valid())
        return own(passes::addSampleHeatMapPass(graph, shaders, frame.samples, foveation.minSamples,
                                                foveation.maxSamples));
      auto counts = passes::addUniformSampleCountPass(graph, foveation.maxSamples);
      if (!counts) return std::unexpected(counts.error());
      return labelled(graph, shaders,
                      passes::addSampleHeatMapPass(graph, shaders, *counts, foveation.minSamples,
                                                   foveation.maxSamples),
                      uniformSamplesText(settings));
    }
    case WalkView::rate: {
      if (frame.rateTiles.valid())
        return own(
            passes::addAoRateTileViewPass(graph, shaders, frame.rateTiles, frame.rateTileSizePx));
      auto tiles = passes::addUniformRateTilesPass(graph, foveation::kAoRateFull);
      if (!tiles) return std::unexpected(tiles.error());
      return labelled(
          graph, shaders,
          passes::addAoRateTileViewPass(graph, shaders, *tiles, foveation::kAoRateTileSizePx),
          core::concat(gazeBudget ? passes::aoModeName(ran) : uniformAoReason(settings),
                       ": every tile at rate 1 (M: multirate)"));
    }
    case WalkView::history:
      if (frame.aoHistoryWeight.valid())
        return own(passes::addGrayViewPass(graph, shaders, frame.aoHistoryWeight));
      // Nothing accumulates: every pixel's history weight is 0.
      return labelled(graph, shaders,
                      passes::addUniformColourPass(graph, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)),
                      "temporal accumulation off: no history (T)");
    case WalkView::final:
    case WalkView::ao: break;
  }
  return ShownView{frame.display, {}};
}

}  // namespace fovea::game
