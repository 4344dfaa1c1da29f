#include "game/tour_stage.hpp"

#include <cstdio>
#include <filesystem>

#include "engine/core/clock.hpp"
#include "engine/gpu/debug.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::game {

namespace fs = std::filesystem;

core::Result<std::unique_ptr<TourStage>> TourStage::open(const WalkOptions& options,
                                                         GazeClock gazeClock) {
  std::unique_ptr<TourStage> stage(new TourStage(options));
  stage->gazeClock_ = gazeClock;
  if (auto loaded = loadWalkScene(options.scene, options.buildDir, stage->scene_); !loaded)
    return std::unexpected(loaded.error());
  if (options.camera) {
    auto found = anim::findCameraPath(stage->scene_.paths, *options.camera);
    if (!found) return core::fail("--camera: ", found.error().message);
    stage->path_ = *found;
  } else if (!stage->scene_.paths.empty()) {
    stage->path_ = &stage->scene_.paths.front();
  } else {
    return core::fail(options.scene.string(), ": the scene has no camera path to ride");
  }

  auto display = walkDisplay(options, stage->scene_.display, options.size);
  if (!display) return std::unexpected(display.error());
  stage->display_ = *display;
  // The gaze device sees the tour's virtual time, so a trace or the
  // synthetic observer plays back the same on every machine; a tracker
  // process streams in real time and sees the steady clock.
  stage->gazeClockSec_ = stage->timesOf(0).gazeSec;
  const double* clock = &stage->gazeClockSec_;
  gaze::Clock deviceClock = [clock] { return *clock; };
  if (gazeClock == GazeClock::steady) deviceClock = gaze::steadyClock();
  auto gaze = GazeInput::open(options.gaze, stage->display_, std::move(deviceClock));
  if (!gaze) return std::unexpected(gaze.error());
  stage->gaze_.emplace(std::move(*gaze));

  std::error_code error;
  fs::create_directories(options.out, error);
  if (error) return core::fail("--out ", options.out.string(), ": ", error.message());

  auto context = gpu::createHeadlessContext({.debugContext = true});
  if (!context) return std::unexpected(context.error());
  stage->context_ = std::move(*context);
  gpu::enableDebugOutput();
  std::printf("context: %s\n", gpu::describe(stage->context_->info()).c_str());
  stage->ao_ = walkAoSettings(options, stage->scene_.ao);
  std::printf("ao estimator: %s, radius %g m, intensity %g\n",
              passes::aoEstimatorName(stage->ao_.estimator), stage->ao_.radiusM,
              stage->ao_.intensity);

  // The tour shows the cathedral lit, with the lamp swinging (AO on moving
  // geometry) unless the scene is held still.
  stage->props_ = CathedralProps::find(stage->scene_.world);
  for (std::size_t i = 0; i < stage->props_.candles().size(); ++i)
    stage->props_.light(stage->scene_.world, i);
  const std::vector<NamedCamera> cameras = namedCameras(stage->scene_);
  if (!cameras.empty()) stage->lens_ = cameras.front();
  return stage;
}

TourFrameTimes TourStage::timesOf(int frame) const {
  const double start = path_->startSec();
  if (options_.stillCamera) {
    return {.gazeSec = start + frame / options_.stillFps, .cameraSec = start, .sceneSec = start};
  }
  const int n = options_.frames;
  const double x = n > 1 ? static_cast<double>(frame) / (n - 1) : 0.0;
  const double t = start + x * path_->durationSec();
  return {.gazeSec = t, .cameraSec = t, .sceneSec = t};
}

const foveation::FoveaGaze& TourStage::advance(const TourFrameTimes& times) {
  props_.animate(scene_.world, times.sceneSec);
  scene::updateWorldTransforms(scene_.world);
  scene::updateWorldBounds(scene_.world);
  gazeClockSec_ = times.gazeSec;
  return gaze_->update(gazeClock_ == GazeClock::steady ? core::steadySeconds() : times.gazeSec);
}

TourFrame TourStage::startFrame(int frame) {
  TourFrame out;
  out.times = timesOf(frame);
  out.settings.ao = ao_;
  out.settings.display = display_;
  out.settings.gaze = advance(out.times);
  out.view = viewAt(out.times);
  return out;
}

FrameView TourStage::viewAt(const TourFrameTimes& times) const {
  return viewOn(*path_, times.cameraSec);
}

FrameView TourStage::viewOn(const anim::CameraPath& path, double cameraSec) const {
  FrameView view;
  view.pose = path.at(cameraSec);
  view.size = options_.size;
  if (lens_) {
    view.verticalFovRad = lens_->verticalFovRad;
    view.nearM = lens_->nearM;
  }
  return view;
}

std::string TourStage::describe() const {
  char text[512];
  if (options_.stillCamera) {
    std::snprintf(text, sizeof text,
                  "scene \"%s\", camera still at the start of path \"%s\" (scene held still), "
                  "%d frames at %.4g Hz and %dx%d, gaze %s",
                  scene_.name.c_str(), path_->name().c_str(), options_.frames, options_.stillFps,
                  options_.size.x, options_.size.y, gaze_->describe().c_str());
  } else {
    std::snprintf(text, sizeof text,
                  "scene \"%s\", camera path \"%s\" (%.1f m, %.1f s), %d frames at %dx%d, gaze %s",
                  scene_.name.c_str(), path_->name().c_str(), path_->lengthM(),
                  path_->durationSec(), options_.frames, options_.size.x, options_.size.y,
                  gaze_->describe().c_str());
  }
  return text;
}

}  // namespace fovea::game
