#pragma once
// What both headless runs stand on (the timing tour and the flicker
// measurement, docs/game.md): the scene with its candles lit, the camera
// path, the display, the gaze tracker on the tour's virtual clock, the EGL
// context and the frame renderer; and, per frame, when the gaze, the camera
// and the scene are.
//
// Moving (the default): frame i of N is at start + i/(N−1) · duration for
// all three. Still (--still): the camera sits at the path's first pose and
// the scene holds at that time too (the lamp mid-swing, the flames frozen),
// while the gaze runs on at --fps frames a second, so the gaze is the only
// thing that changes between frames.
//
// The gaze runs on the tour's virtual clock (GazeClock::tour: a trace or the
// synthetic observer plays back the same everywhere), or on the steady clock
// (GazeClock::steady: the soak run's tracker is a real process on loopback,
// streaming in real time, game/soak_run.hpp).
#include <memory>
#include <optional>
#include <string>

#include "engine/anim/camera_path.hpp"
#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/foveation/fovea_gaze.hpp"
#include "engine/gpu/context.hpp"
#include "game/cathedral_props.hpp"
#include "game/frame_renderer.hpp"
#include "game/gaze_input.hpp"
#include "game/walk_options.hpp"
#include "game/walk_scene.hpp"

namespace fovea::game {

struct TourFrameTimes {
  double gazeSec = 0.0;    // the gaze device's clock
  double cameraSec = 0.0;  // on the camera path's clock
  double sceneSec = 0.0;   // the props' animation
};

// One frame as both runs start it: its times, its view, and the frame
// settings with the display, the frame's gaze and the walk's AO
// (TourStage::ao(): the caller sets the mode).
struct TourFrame {
  TourFrameTimes times;
  FrameView view;
  passes::DeferredFrameSettings settings;
};

enum class GazeClock { tour, steady };

class TourStage {
 public:
  // Built on the heap and never moved: the gaze device's clock reads gazeClockSec_.
  // Without --camera the camera path is the scene's first.
  static core::Result<std::unique_ptr<TourStage>> open(const WalkOptions& options,
                                                       GazeClock gazeClock = GazeClock::tour);
  TourStage(const TourStage&) = delete;
  TourStage& operator=(const TourStage&) = delete;

  TourFrameTimes timesOf(int frame) const;
  // Animates the scene at times.sceneSec and drains the gaze device up to
  // times.gazeSec (on the steady clock: up to now): the frame's gaze,
  // through the game's filter and widening.
  const foveation::FoveaGaze& advance(const TourFrameTimes& times);
  FrameView viewAt(const TourFrameTimes& times) const;
  // The view from any of the scene's paths at `cameraSec` on its clock.
  FrameView viewOn(const anim::CameraPath& path, double cameraSec) const;
  // timesOf(i), then advance() and viewAt() at those times.
  TourFrame startFrame(int frame);
  // "scene "…", camera path "…" (… m, … s), N frames at WxH, gaze …" or, still,
  // "camera still at the start of path "…", N frames at F Hz, …".
  std::string describe() const;

  const WalkOptions& options() const { return options_; }
  const foveation::DisplayGeometry& display() const { return display_; }
  // The walk's AO: the scene's and the command line's choice (walkAoSettings).
  const passes::GdSsaoSettings& ao() const { return ao_; }
  const gpu::ContextInfo& contextInfo() const { return context_->info(); }
  const GazeInput& gaze() const { return *gaze_; }
  scene::LoadedScene& scene() { return scene_; }
  FrameRenderer& renderer() { return renderer_; }

 private:
  explicit TourStage(const WalkOptions& options) : options_(options) {}

  WalkOptions options_;
  scene::LoadedScene scene_;
  const anim::CameraPath* path_ = nullptr;  // in scene_.paths
  foveation::DisplayGeometry display_;
  passes::GdSsaoSettings ao_;
  GazeClock gazeClock_ = GazeClock::tour;
  double gazeClockSec_ = 0.0;
  std::optional<GazeInput> gaze_;
  std::optional<NamedCamera> lens_;  // the scene's first camera: field of view and near plane
  CathedralProps props_;
  // Declared after the context so that their GL objects are released first.
  std::unique_ptr<gpu::Context> context_;
  FrameRenderer renderer_;
};

}  // namespace fovea::game
