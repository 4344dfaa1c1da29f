#include "game/walk_input.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <initializer_list>

namespace fovea::game {
namespace {

constexpr float kMouseLookRadPerPx = 0.003f;
constexpr float kKeyLookRadPerSec = 1.5f;

}  // namespace

bool WalkInputReader::down(int key) const {
  return window_.keyDown(key) || (script_ && script_->keyDown(key));
}

bool WalkInputReader::pressed(int key) {
  const bool now = down(key);
  const bool edge = now && !wasDown_[key];
  wasDown_[key] = now;
  return edge;
}

WalkInput WalkInputReader::walk(double dtSec) {
  // 1 while any of the keys is down.
  auto held = [this](std::initializer_list<int> keys) {
    return std::any_of(keys.begin(), keys.end(), [this](int key) { return down(key); }) ? 1.0f
                                                                                        : 0.0f;
  };
  WalkInput input;
  input.move.y = held({GLFW_KEY_W, GLFW_KEY_UP}) - held({GLFW_KEY_S, GLFW_KEY_DOWN});
  input.move.x = held({GLFW_KEY_D, GLFW_KEY_RIGHT}) - held({GLFW_KEY_A, GLFW_KEY_LEFT});
  input.run = down(GLFW_KEY_LEFT_SHIFT) || down(GLFW_KEY_RIGHT_SHIFT);
  const float keyTurn = kKeyLookRadPerSec * static_cast<float>(std::min(dtSec, 0.1));
  input.yawDeltaRad = (held({GLFW_KEY_J}) - held({GLFW_KEY_L})) * keyTurn;
  input.pitchDeltaRad = (held({GLFW_KEY_I}) - held({GLFW_KEY_K})) * keyTurn;
  const auto cursor = window_.cursorPosition();
  if (window_.mouseButtonDown(GLFW_MOUSE_BUTTON_RIGHT) && cursor && lastCursor_) {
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
    if (pressed(GLFW_KEY_0 + digit)) actions.cameras.push_back(digit);
  actions.quit = pressed(GLFW_KEY_ESCAPE);
  actions.toggleHelp = pressed(GLFW_KEY_H);
  actions.toggleHud = pressed(GLFW_KEY_TAB);
  actions.nextAoMode = pressed(GLFW_KEY_M);
  actions.flipAoMode = pressed(GLFW_KEY_B);
  actions.nextView = pressed(GLFW_KEY_V);
  actions.toggleGazeCursor = pressed(GLFW_KEY_G);
  actions.toggleFullscreen = pressed(GLFW_KEY_F11);
  actions.toggleVsync = pressed(GLFW_KEY_F9);
  actions.screenshot = pressed(GLFW_KEY_P);
  actions.fewerSamples = pressed(GLFW_KEY_LEFT_BRACKET);
  actions.moreSamples = pressed(GLFW_KEY_RIGHT_BRACKET);
  return actions;
}

}  // namespace fovea::game
