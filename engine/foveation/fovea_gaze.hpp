#pragma once
// The gaze as the renderer reads it: one small value a frame, made by
// gaze::GazeTracker (filter + fovea widening) and held as it is by the
// GD-SSAO node's inputs. Nothing between the tracker and the sample budget
// copies or renames its fields.
#include <glm/vec2.hpp>

namespace fovea::foveation {

struct FoveaGaze {
  // Render pixels, origin top-left, +y down; may lie off the screen. Before
  // the tracker's first valid sample it rests at the screen centre; a lost
  // gaze keeps its last position.
  glm::dvec2 positionPx{0.0};
  // The tracker's filter holds a measured gaze (false while lost): for HUDs
  // and objectives. The renderer's reaction to a lost gaze is already in the
  // three fields below (gaze::FoveaWidening decided it).
  bool valid = false;
  double scaleMultiplier = 1.0;  // multiplies s: a wider fovea in saccades and while lost
  bool fullQuality = false;      // fallback: every pixel gets Nmax samples
  bool atScreenCentre = false;   // fallback: foveate around the screen centre, not positionPx
  bool operator==(const FoveaGaze&) const = default;
};

}  // namespace fovea::foveation
