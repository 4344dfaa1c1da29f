#pragma once
// The player's input for one window frame: the keyboard and the mouse (and
// the keys an InputScript holds) turned into WalkActions. Walking and
// looking count while a key is held; every other key acts once, on the frame
// it goes down. The key bindings are listed in kWalkHelp (game/hud.cpp).
#include <map>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/window.hpp"
#include "game/input_script.hpp"
#include "game/walker.hpp"

namespace fovea::game {

struct WalkActions {
  WalkInput walk;                 // W A S D / arrows, Shift, J L I K, right mouse held
  std::vector<int> cameras;       // digits pressed: 0 walk, 1..9 camera paths
  bool quit = false;              // Esc
  bool toggleHelp = false;        // H
  bool toggleHud = false;         // Tab
  bool hudSections = false;       // F1: open or close every HUD section
  bool nextAoMode = false;        // M
  bool toggleTemporal = false;    // T: temporal accumulation of the AO
  bool nextAoEstimator = false;   // E
  bool flipAoMode = false;        // B
  bool nextView = false;          // V
  bool toggleGazeCursor = false;  // G
  bool toggleFullscreen = false;  // F11
  bool toggleVsync = false;       // F9
  bool screenshot = false;        // P
  bool fewerSamples = false;      // [
  bool moreSamples = false;       // ]
};

class WalkInputReader {
 public:
  // `script` (may be null) holds keys down as if pressed on the keyboard.
  WalkInputReader(const gpu::Window& window, const InputScript* script)
      : window_(window), script_(script) {}
  // Reads once a frame, after the window's events were polled; `dtSec`
  // scales the keyboard's turning.
  WalkActions read(double dtSec);

 private:
  bool down(gpu::Key key) const;
  bool pressed(gpu::Key key);  // went down since the last read
  WalkInput walk(double dtSec);

  const gpu::Window& window_;
  const InputScript* script_;
  std::map<gpu::Key, bool> wasDown_;
  std::optional<glm::dvec2> lastCursor_;
};

}  // namespace fovea::game
