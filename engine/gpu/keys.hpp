#pragma once
// The keys and mouse buttons the engine's window reports, without GLFW: the
// game and its input scripts name keys with these, and gpu/window.cpp alone
// maps them to GLFW's codes. Only the keys something uses are listed.
#include <optional>
#include <string>
#include <string_view>

namespace fovea::gpu {

enum class Key {
  W,
  A,
  S,
  D,
  Up,
  Down,
  Left,
  Right,
  LeftShift,
  RightShift,
  J,
  L,
  I,
  K,
  Digit0,
  Digit1,
  Digit2,
  Digit3,
  Digit4,
  Digit5,
  Digit6,
  Digit7,
  Digit8,
  Digit9,
  M,
  T,
  E,
  B,
  V,
  G,
  H,
  P,
  Tab,
  Escape,
  F1,
  F9,
  F11,
  LeftBracket,
  RightBracket,
};

enum class MouseButton { Right };

// The key for the digit 0..9 (Digit0 + digit).
Key digitKey(int digit);

// The names input scripts and the help overlay use (W, SHIFT, 1, F11,
// LBRACKET, ...); nullopt for a name not in the table.
std::optional<Key> keyFromName(std::string_view name);
// Every name, sorted, separated by spaces.
std::string keyNames();

}  // namespace fovea::gpu
