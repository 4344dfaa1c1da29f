#include "engine/gpu/keys.hpp"

#include <map>

namespace fovea::gpu {
namespace {

// The one table of key names. Only these digits and SHIFT (the left one)
// have names: the scripts never needed more.
const std::map<std::string_view, Key>& nameTable() {
  static const std::map<std::string_view, Key> table = {{"W", Key::W},
                                                        {"A", Key::A},
                                                        {"S", Key::S},
                                                        {"D", Key::D},
                                                        {"UP", Key::Up},
                                                        {"DOWN", Key::Down},
                                                        {"LEFT", Key::Left},
                                                        {"RIGHT", Key::Right},
                                                        {"SHIFT", Key::LeftShift},
                                                        {"J", Key::J},
                                                        {"L", Key::L},
                                                        {"I", Key::I},
                                                        {"K", Key::K},
                                                        {"0", Key::Digit0},
                                                        {"1", Key::Digit1},
                                                        {"2", Key::Digit2},
                                                        {"3", Key::Digit3},
                                                        {"4", Key::Digit4},
                                                        {"5", Key::Digit5},
                                                        {"M", Key::M},
                                                        {"T", Key::T},
                                                        {"E", Key::E},
                                                        {"B", Key::B},
                                                        {"V", Key::V},
                                                        {"G", Key::G},
                                                        {"H", Key::H},
                                                        {"P", Key::P},
                                                        {"TAB", Key::Tab},
                                                        {"F1", Key::F1},
                                                        {"F9", Key::F9},
                                                        {"F11", Key::F11},
                                                        {"ESCAPE", Key::Escape},
                                                        {"LBRACKET", Key::LeftBracket},
                                                        {"RBRACKET", Key::RightBracket}};
  return table;
}

}  // namespace

Key digitKey(int digit) { return static_cast<Key>(static_cast<int>(Key::Digit0) + digit); }

std::optional<Key> keyFromName(std::string_view name) {
  const auto it = nameTable().find(name);
  if (it == nameTable().end()) return std::nullopt;
  return it->second;
}

std::string keyNames() {
  std::string names;
  for (const auto& [name, key] : nameTable()) {
    if (!names.empty()) names += ' ';
    names += name;
  }
  return names;
}

}  // namespace fovea::gpu
