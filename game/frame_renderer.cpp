#include "game/frame_renderer.hpp"

#include "engine/foveation/sample_budget.hpp"
#include "engine/passes/foveation_views.hpp"
#include "engine/passes/present.hpp"
#include "engine/render/frame_lists.hpp"
#include "engine/scene/camera.hpp"
#include "game/walk_views.hpp"

namespace fovea::game {

const char* walkViewName(WalkView view) {
  switch (view) {
    case WalkView::final: return "final";
    case WalkView::ao: return "ao";
    case WalkView::roi: return "roi";
    case WalkView::samples: return "samples";
    case WalkView::rate: return "rate";
    case WalkView::history: return "history";
  }
  return "?";
}

core::Result<RenderedFrame> FrameRenderer::render(scene::LoadedScene& scene, const FrameView& view,
                                                  passes::DeferredFrameSettings settings,
                                                  graph::Executor& executor,
                                                  const gpu::Framebuffer* window) {
  if (view.size.x <= 0 || view.size.y <= 0)
    return core::fail("frame size ", view.size.x, "x", view.size.y, ": nothing to render");
  const glm::mat4 viewMatrix = glm::inverse(view.pose.world());
  const float aspect = static_cast<float>(view.size.x) / static_cast<float>(view.size.y);
  const glm::mat4 projection =
      scene::reversedZInfinitePerspective(view.verticalFovRad, aspect, view.nearM);
  auto lists = render::collectFrameLists(scene.world, scene.assets, gpuScene_, viewMatrix,
                                         projection, scene.textured);
  if (!lists) return std::unexpected(lists.error());
  settings.lighting.specular = scene.specular;
  // The scene's look (exposure, ambient, sky) over the defaults.
  if (scene.look.exposure) settings.composite.exposure = scene.look.exposure;
  if (scene.look.autoExposureKey) settings.composite.autoExposure.key = *scene.look.autoExposureKey;
  if (scene.look.ambient) settings.lighting.ambient = *scene.look.ambient;
  if (scene.look.skyColor) settings.lighting.skyColor = *scene.look.skyColor;
  // The debug views show what the AO did (walk_views.hpp); the composite
  // shows AO under them (or is not shown), so the G-buffer writes no albedo
  // or specular for them. With AO off they show the frame, labelled.
  if (!settings.aoHistory) settings.aoHistory = &aoHistory_;
  if (view.view != WalkView::final) settings.composite.view = passes::CompositeView::ao;
  if (settings.ao.mode == passes::AoMode::off)
    settings.composite.view = passes::CompositeView::final;

  graph_ = std::make_unique<graph::RenderGraph>(view.size);
  auto added = passes::addDeferredFrame(*graph_, shaders_, {lists->draws, viewMatrix, projection},
                                        lists->lights, settings);
  if (!added) return std::unexpected(added.error());
  RenderedFrame frame{nullptr, *added, {}};
  auto views = addWalkViewPasses(*graph_, shaders_, view.view, *added, settings);
  if (!views) return std::unexpected(views.error());
  graph::Texture shown = views->image;
  frame.viewNote = std::move(views->note);
  if (view.showGaze) {
    auto overlaid = passes::addGazeOverlayPass(*graph_, shaders_, shown, settings.gaze.positionPx);
    if (!overlaid) return std::unexpected(overlaid.error());
    shown = *overlaid;
  }
  frame.outputs.display = shown;
  graph_->markOutput(shown);
  if (window) passes::addPresentPass(*graph_, shown, graph_->importFramebuffer("window", *window));
  if (auto compiled = graph_->compile(executor.limits()); !compiled)
    return std::unexpected(compiled.error());
  if (auto executed = graph_->execute(executor); !executed)
    return std::unexpected(executed.error());
  frame.display = &graph_->outputTexture(shown);
  return frame;
}

core::Result<void> FrameRenderer::uploadScene(const scene::LoadedScene& scene) {
  const scene::SceneAssets& assets = scene.assets;
  for (std::uint32_t i = 0; i < assets.meshes.size(); ++i) gpuScene_.meshes.get({i}, assets);
  if (!scene.textured || assets.textures.empty()) return {};
  for (std::uint32_t i = 0; i < assets.textures.size(); ++i)
    if (auto texture = gpuScene_.textures.get({i}, assets); !texture)
      return std::unexpected(texture.error());
  gpuScene_.textures.sampler();
  return {};
}

double meanSamplesPerPixel(const RenderedFrame& frame, const passes::GdSsaoSettings& ao,
                           glm::ivec2 size) {
  const passes::DeferredFrameOutputs& out = frame.outputs;
  const double pixels = double(size.x) * double(size.y);
  switch (out.effectiveAo) {
    case passes::AoMode::off: return 0.0;
    case passes::AoMode::full: {
      const double rate = ao.rate;
      return ao.foveation.maxSamples / (rate * rate);
    }
    case passes::AoMode::gaze: break;
    case passes::AoMode::multirate:
      // Each rate-r sample stands for r² pixels.
      return foveation::aoRateWork(out.budget, out.rateTileClasses).multiRateSamples / pixels;
  }
  return foveation::meanSampleCount(out.budget, size.x, size.y);
}

}  // namespace fovea::game
