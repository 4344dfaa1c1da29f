#pragma once
// What the toggle keys switch, kept from frame to frame: the AO mode, its
// estimator and its sample budget, the debug view, the gaze cursor, vsync; and the HUD's and
// the window's own switches (help, HUD and its sections, fullscreen).
#include "engine/gpu/window.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "game/frame_renderer.hpp"
#include "game/hud.hpp"
#include "game/walk_input.hpp"

namespace fovea::game {

struct WalkToggles {
  passes::DeferredFrameSettings settings;  // AO mode (M, B), estimator (E), Nmax ([ ])
  WalkView view = WalkView::final;         // V
  bool showGaze = false;                   // G
  bool vsync = true;                       // F9
};

// Applies one frame's actions to the toggles, the HUD (H also prints the
// help) and the window.
void applyToggles(const WalkActions& actions, WalkToggles& toggles, Hud& hud, gpu::Window& window);

}  // namespace fovea::game
