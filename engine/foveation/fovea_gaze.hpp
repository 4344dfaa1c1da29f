#pragma once
// The gaze as the renderer reads it: one small value a frame, made by
// gaze::GazeTracker (filter + fovea widening) and held as it is by the
// GD-SSAO node's inputs. Nothing between the tracker and the sample budget
// copies or renames its fields.
#include <optional>

#include <glm/vec2.hpp>

namespace fovea::foveation {

// How the renderer reacts to the gaze's state (gaze::FoveaWidening decides
// it from fixations, saccades and losses): a wider fovea, or a fallback.
struct FoveaAdjustment {
  double scaleMultiplier = 1.0;  // multiplies s: a wider fovea in saccades and while lost
  bool fullQuality = false;      // fallback: every pixel gets Nmax samples
  bool atScreenCentre = false;   // fallback: foveate around the screen centre, not the gaze
  bool inFallback() const { return fullQuality || atScreenCentre; }
  bool operator==(const FoveaAdjustment&) const = default;
};

struct FoveaGaze {
  // Render pixels, origin top-left, +y down; may lie off the screen. Before
  // the tracker's first valid sample it rests at the screen centre; a lost
  // gaze keeps its last position.
  glm::dvec2 positionPx{0.0};
  // The tracker's filter holds a measured gaze (false while lost): for HUDs
  // and objectives. The renderer's reaction to a lost gaze is already in
  // `adjustment`.
  bool valid = false;
  FoveaAdjustment adjustment{};
  bool operator==(const FoveaGaze&) const = default;
};

// The farthest from the picture's centre, in render pixels, that the renderer
// takes a gaze at face value. A gaze farther out (corrupt input, or a viewer
// looking almost 90 degrees away) is moved in along the same direction to
// this distance: on the paper's display that turns each eye->gaze ray by
// under 0.01 degrees, while the budget's float arithmetic stays finite (the
// squares of a 1e30 px gaze overflow float and would give every pixel Nmax).
inline constexpr double kFarthestGazePx = 1e7;

// The gaze position the renderer may use: nullopt for a position that is not
// finite (no direction to keep: the renderer treats it as a lost gaze and
// falls back to full quality); otherwise the position, pulled in to
// kFarthestGazePx from centrePx when it lies farther.
std::optional<glm::dvec2> renderableGazePx(glm::dvec2 positionPx, glm::dvec2 centrePx);

}  // namespace fovea::foveation
