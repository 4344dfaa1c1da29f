#include "tools/bench/lit_capture.hpp"

#include "engine/gpu/readback.hpp"
#include "engine/reference/auto_exposure.hpp"
#include "engine/render/frame_lists.hpp"

namespace fovea::tools {
namespace {

// The lighting pass's RGB output (RGBA16F), top row first.
core::Result<std::vector<glm::vec3>> renderLit(const ViewSetup& setup,
                                               const render::FrameLists& lists,
                                               const passes::DeferredFrameSettings& settings,
                                               gpu::ShaderLibrary& shaders,
                                               graph::Executor& executor) {
  graph::RenderGraph frame(setup.size);
  auto outputs = passes::addDeferredFrame(
      frame, shaders, {lists.draws, setup.view, setup.projection}, lists.lights, settings);
  if (!outputs) return std::unexpected(outputs.error());
  frame.markOutput(outputs->lit);
  if (auto ok = frame.compile(executor.limits()); !ok) return std::unexpected(ok.error());
  if (auto ok = frame.execute(executor); !ok) return std::unexpected(ok.error());
  const auto rgba = frame.outputTexture(outputs->lit).readFloats(gpu::RowOrder::topFirst);
  std::vector<glm::vec3> rgb(rgba.size() / 4);
  for (std::size_t i = 0; i < rgb.size(); ++i)
    rgb[i] = {rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]};
  return rgb;
}

}  // namespace

core::Result<reference::LitParts> captureLitParts(LoadedScene& loaded, const ViewSetup& setup,
                                                  const passes::DeferredFrameSettings& settings,
                                                  gpu::ShaderLibrary& shaders,
                                                  render::GpuSceneCache& gpuScene,
                                                  graph::Executor& executor) {
  auto lists = render::collectFrameLists(loaded.world, loaded.assets, gpuScene, setup.view,
                                         setup.projection, loaded.textured);
  if (!lists) return std::unexpected(lists.error());
  // With AO off the lighting pass writes ambient · albedo + direct: AO is
  // applied afterwards, on the CPU, per method.
  passes::DeferredFrameSettings lit = settings;
  lit.ao = passes::offAo();
  auto all = renderLit(setup, *lists, lit, shaders, executor);
  if (!all) return std::unexpected(all.error());
  lit.lighting.ambient = glm::vec3(0.0f);
  auto direct = renderLit(setup, *lists, lit, shaders, executor);
  if (!direct) return std::unexpected(direct.error());

  reference::LitParts parts;
  parts.size = setup.size;
  parts.aoOnAllTerms = settings.lighting.aoOnAllTerms;
  parts.aoIntensity = settings.ao.intensity;
  // One exposure for every method's frame of this view: the fixed one, else
  // the automatic exposure of the frame lit without AO (the CPU twin of the
  // auto-exposure pass), so that no method's AO error moves the exposure.
  if (settings.composite.exposure) {
    parts.exposure = *settings.composite.exposure;
  } else {
    const passes::AutoExposureSettings& a = settings.composite.autoExposure;
    auto exposure = reference::autoExposure(*all, setup.size,
                                            {.grid = passes::autoExposureGrid,
                                             .delta = passes::autoExposureDelta,
                                             .key = a.key,
                                             .minExposure = a.minExposure,
                                             .maxExposure = a.maxExposure});
    if (!exposure) return std::unexpected(exposure.error());
    parts.exposure = *exposure;
  }
  parts.ambient.resize(all->size());
  // Never below 0: ambient · albedo ≥ 0, and the pass's clamp at 65000 and
  // the rounding to half floats are both monotone.
  for (std::size_t i = 0; i < all->size(); ++i) parts.ambient[i] = (*all)[i] - (*direct)[i];
  parts.direct = std::move(*direct);
  return parts;
}

}  // namespace fovea::tools
