#include "game/walk_toggles.hpp"

#include <cstdio>

namespace fovea::game {
namespace {

constexpr int kMostSamples = 64;

passes::AoMode nextAoMode(passes::AoMode mode) {
  switch (mode) {
    case passes::AoMode::off: return passes::AoMode::full;
    case passes::AoMode::full: return passes::AoMode::gaze;
    case passes::AoMode::gaze: return passes::AoMode::multirate;
    case passes::AoMode::multirate: return passes::AoMode::off;
  }
  return passes::AoMode::gaze;
}

WalkView nextView(WalkView view) {
  switch (view) {
    case WalkView::final: return WalkView::ao;
    case WalkView::ao: return WalkView::roi;
    case WalkView::roi: return WalkView::samples;
    case WalkView::samples: return WalkView::rate;
    case WalkView::rate: return WalkView::history;
    case WalkView::history: return WalkView::final;
  }
  return WalkView::final;
}

}  // namespace

void applyToggles(const WalkActions& actions, WalkToggles& toggles, Hud& hud, gpu::Window& window) {
  if (actions.toggleHelp) {
    hud.toggleHelp();
    std::printf("%s", kWalkHelp);
  }
  if (actions.toggleHud) hud.toggleVisible();
  if (actions.hudSections) hud.toggleSections();
  auto& ao = toggles.settings.ao;
  if (actions.nextAoMode) ao.mode = nextAoMode(ao.mode);
  if (actions.toggleTemporal) ao.temporal.enabled = !ao.temporal.enabled;
  if (actions.nextAoEstimator) ao.estimator = ao::nextAoEstimator(ao.estimator);
  if (actions.flipAoMode)
    ao.mode = ao.mode == passes::AoMode::gaze ? passes::AoMode::full : passes::AoMode::gaze;
  if (actions.nextView) toggles.view = nextView(toggles.view);
  if (actions.toggleGazeCursor) toggles.showGaze = !toggles.showGaze;
  if (actions.toggleFullscreen) window.toggleFullscreen();
  if (actions.toggleVsync) window.setVsync(toggles.vsync = !toggles.vsync);
  auto& foveation = ao.foveation;
  if (actions.fewerSamples && foveation.maxSamples > foveation.minSamples) --foveation.maxSamples;
  if (actions.moreSamples && foveation.maxSamples < kMostSamples) ++foveation.maxSamples;
}

}  // namespace fovea::game
