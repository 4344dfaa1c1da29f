#pragma once
// The heads-up display (Dear ImGui, Debian's libimgui with its GLFW and
// OpenGL 3 backends): fps and a frame-time graph, per-pass GPU times from
// the render graph, AO mode and parameters, display geometry, gaze source
// and state, debug views, the A/B flip, the screenshot button and the help
// overlay. It draws straight into the window after the frame's graph has
// run, so it is in none of the timed passes and in no screenshot.
//
// Compact by default, so the picture stays visible: a small font, the
// frame-time line and graph, one status line and the candles, with every
// section collapsed under its header (one click opens it; F1 opens them all,
// or closes them all when all are open; Tab hides the HUD).
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/foveation/fovea_gaze.hpp"
#include "engine/gaze/gaze.hpp"
#include "engine/gpu/timer.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "game/frame_renderer.hpp"
#include "game/screen_cover.hpp"

struct GLFWwindow;

namespace fovea::game {

// What the HUD shows, and the settings it may change (pointers into the game).
struct HudModel {
  double frameMs = 0.0;
  const gpu::FrameTimings* timings = nullptr;
  passes::DeferredFrameSettings* settings = nullptr;
  passes::AoMode effectiveAo = passes::AoMode::off;
  double meanSamples = 0.0;
  WalkView* view = nullptr;
  std::string viewNote;  // what the view's label says (RenderedFrame::viewNote)
  bool* showGaze = nullptr;
  foveation::DisplayGeometry display;
  std::string gazeSource;
  gaze::Gaze gaze;
  foveation::FoveaGaze fovea;  // the widening or fallback in force
  std::string camera;
  std::size_t candlesLit = 0, candles = 0;
  double completedAtSec = -1.0;
  bool screenshotRequested = false;  // out: the button was pressed
};

class Hud {
 public:
  static core::Result<std::unique_ptr<Hud>> create(GLFWwindow* window);
  ~Hud();
  Hud(const Hud&) = delete;
  Hud& operator=(const Hud&) = delete;

  void draw(HudModel& model);
  void toggleVisible() { visible_ = !visible_; }
  void toggleHelp() { help_ = !help_; }
  // F1: every section open, or, when they all are, every section closed.
  void toggleSections() { openAll_ = !allOpen_; }
  // The windows the latest draw() put on screen, as ImGui placed them.
  const std::vector<ScreenRect>& drawnWindows() const { return drawn_; }
  // True while a HUD widget has the keyboard (the game then ignores keys).
  bool wantsKeyboard() const;

 private:
  Hud() = default;
  // A section header, collapsed unless opened (by a click or F1).
  bool section(const char* name);
  bool visible_ = true;
  bool help_ = false;
  bool allOpen_ = false;         // every section was open in the latest draw
  std::optional<bool> openAll_;  // F1's request, applied in the next draw
  bool everyOpen_ = true;        // no section drawn so far in this draw was closed
  std::vector<ScreenRect> drawn_;
  std::array<float, 180> frameMs_{};
  std::size_t next_ = 0;
};

// The help overlay's text (also printed on H).
extern const char* const kWalkHelp;

}  // namespace fovea::game
