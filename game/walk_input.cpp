#include "game/walk_input.hpp"

#include <algorithm>
#include <initializer_list>

namespace fovea::game {
namespace {

constexpr float kMouseLookRadPerPx = 0.003f;
constexpr float kKeyLookRadPerSec = 1.5f;

}  // namespace

bool WalkInputReader::down(gpu::Key key) const {
  return window_.keyDown(key) || (script_ && script_->keyDown(key));
}

bool WalkInputReader::pressed(gpu::Key key) {
  const bool now = down(key);
  const bool edge = now && !wasDown_[key];
  wasDown_[key] = now;
  return edge;
}

WalkInput WalkInputReader::walk(double dtSec) {
  // 1 while any of the keys is down.
  auto held = [this](std::initializer_list<gpu::Key> keys) {
    return std::any_of(keys.begin(), keys.end(), [this](gpu::Key key) { return down(key); }) ? 1.0f
                                                                                             : 0.0f;
  };
  WalkInput input;
  input.move.y = held({gpu::Key::W, gpu::Key::Up}) - held({gpu::Key::S, gpu::Key::Down});
  input.move.x = held({gpu::Key::D, gpu::Key::Right}) - held({gpu::Key::A, gpu::Key::Left});
  input.run = down(gpu::Key::LeftShift) || down(gpu::Key::RightShift);
  const float keyTurn = kKeyLookRadPerSec * static_cast<float>(std::min(dtSec, 0.1));
  input.yawDeltaRad = (held({gpu::Key::J}) - held({gpu::Key::L})) * keyTurn;
  input.pitchDeltaRad = (held({gpu::Key::I}) - held({gpu::Key::K})) * keyTurn;
  const auto cursor = window_.cursorPosition();
  if (window_.mouseButtonDown(gpu::MouseButton::Right) && cursor && lastCursor_) {
    input.yawDeltaRad -= static_cast<float>(cursor->x - lastCursor_->x) * kMouseLookRadPerPx;
    input.pitchDeltaRad -= static_cast<float>(cursor->y - lastCursor_->y) * kMouseLookRadPerPx;
  }
  lastCursor_ = cursor;
  return input;
}

WalkActions WalkInputReader::read(double dtSec) {
  WalkActions actions;
  actions.walk = walk(dtSec);
  for (int digit = 0; digit <= 9; ++digit)
    if (pressed(gpu::digitKey(digit))) actions.cameras.push_back(digit);
  actions.quit = pressed(gpu::Key::Escape);
  actions.toggleHelp = pressed(gpu::Key::H);
  actions.toggleHud = pressed(gpu::Key::Tab);
  actions.hudSections = pressed(gpu::Key::F1);
  actions.nextAoMode = pressed(gpu::Key::M);
  actions.toggleTemporal = pressed(gpu::Key::T);
  actions.nextAoEstimator = pressed(gpu::Key::E);
  actions.flipAoMode = pressed(gpu::Key::B);
  actions.nextView = pressed(gpu::Key::V);
  actions.toggleGazeCursor = pressed(gpu::Key::G);
  actions.toggleFullscreen = pressed(gpu::Key::F11);
  actions.toggleVsync = pressed(gpu::Key::F9);
  actions.screenshot = pressed(gpu::Key::P);
  actions.fewerSamples = pressed(gpu::Key::LeftBracket);
  actions.moreSamples = pressed(gpu::Key::RightBracket);
  return actions;
}

}  // namespace fovea::game
