#pragma once
// How much of the window the HUD's windows cover: their rectangles as drawn
// (Dear ImGui's positions and sizes after a frame), and the share of the
// screen under their union. The windowshot line reports it, and the Xvfb
// test holds the compact HUD to at most a quarter of a 960 x 540 window.
#include <span>
#include <string>

#include <glm/glm.hpp>

namespace fovea::game {

struct ScreenRect {
  std::string name;
  glm::dvec2 minPx{0.0}, maxPx{0.0};  // window pixels, origin top-left
};

// The share (0..1) of a size.x × size.y screen covered by the union of the
// rectangles, each clipped to the screen (overlaps count once).
double coveredShare(std::span<const ScreenRect> rects, glm::ivec2 size);

// "12.3 % of 960x540 (fovea-walk at 8,8 size 250x130)".
std::string describeCover(std::span<const ScreenRect> rects, glm::ivec2 size);

}  // namespace fovea::game
