#include "game/headless_tour.hpp"

#include <cstdio>
#include <filesystem>

#include "engine/core/file.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/gpu/debug.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"
#include "game/cathedral_props.hpp"
#include "game/frame_renderer.hpp"
#include "game/gaze_input.hpp"
#include "game/screenshot.hpp"
#include "game/tour_report.hpp"
#include "game/walk_scene.hpp"

namespace fovea::game {

namespace fs = std::filesystem;

core::Result<void> runHeadlessTour(const WalkOptions& options) {
  scene::LoadedScene scene;
  if (auto loaded = loadWalkScene(options.scene, options.buildDir, scene); !loaded) return loaded;
  auto found = anim::findCameraPath(scene.paths, *options.camera);
  if (!found) return core::fail("--camera: ", found.error().message);
  const anim::CameraPath& path = **found;

  const auto& d = scene.display;
  auto display = foveation::DisplayGeometry::make(
      d.widthCm, d.heightCm, d.distanceCm, d.resolutionPx, options.size, "the scene's display");
  if (!display) return std::unexpected(display.error());
  // The tour's clock is the path's: the gaze device sees virtual time, so a
  // trace or the synthetic observer plays back the same on every machine.
  double nowSec = 0.0;
  auto gazeInput = GazeInput::open(options.gaze, *display, [&nowSec] { return nowSec; });
  if (!gazeInput) return std::unexpected(gazeInput.error());

  std::error_code error;
  fs::create_directories(options.out, error);
  if (error) return core::fail("--out ", options.out.string(), ": ", error.message());

  auto context = gpu::createHeadlessContext({.debugContext = true});
  if (!context) return std::unexpected(context.error());
  gpu::enableDebugOutput();
  std::printf("context: %s\n", gpu::describe((*context)->info()).c_str());
  // One executor per mode: each keeps its own timer ring, so a frame's times
  // belong to exactly one mode.
  graph::Executor fullExecutor((*context)->info());
  graph::Executor gazeExecutor((*context)->info());
  FrameRenderer renderer;

  // The tour shows the cathedral lit, with the lamp swinging (AO on moving geometry).
  CathedralProps props = CathedralProps::find(scene.world);
  for (std::size_t i = 0; i < props.candles().size(); ++i) props.light(scene.world, i);

  const std::vector<NamedCamera> cameras = namedCameras(scene);
  const NamedCamera* lens = cameras.empty() ? nullptr : &cameras.front();
  std::vector<TourRow> rows;
  std::vector<std::size_t> rowOfExecutedFrame[2];  // [mode] executor frame − 1 → row
  auto collectTimings = [&](int slot, const graph::Executor& executor) {
    const gpu::FrameTimings& timings = executor.timings();
    if (timings.passes.empty() || timings.frame == 0) return;
    const std::size_t index = static_cast<std::size_t>(timings.frame - 1);
    if (index < rowOfExecutedFrame[slot].size())
      rows[rowOfExecutedFrame[slot][index]].timings = timings;
  };

  int written = 0;
  for (int i = 0; i < options.frames; ++i) {
    const double x = options.frames > 1 ? static_cast<double>(i) / (options.frames - 1) : 0.0;
    nowSec = path.startSec() + x * path.durationSec();
    props.animate(scene.world, nowSec);
    scene::updateWorldTransforms(scene.world);
    scene::updateWorldBounds(scene.world);
    passes::DeferredFrameSettings settings;
    settings.display = *display;
    settings.gaze = gazeInput->update(nowSec);
    FrameView view;
    view.pose = path.at(nowSec);
    view.size = options.size;
    if (lens) {
      view.verticalFovRad = lens->verticalFovRad;
      view.nearM = lens->nearM;
    }
    const passes::AoMode order[2][2] = {{passes::AoMode::full, passes::AoMode::gaze},
                                        {passes::AoMode::gaze, passes::AoMode::full}};
    for (passes::AoMode mode : order[i % 2]) {
      settings.ao.mode = mode;
      const int slot = mode == passes::AoMode::gaze ? 1 : 0;
      graph::Executor& executor = slot ? gazeExecutor : fullExecutor;
      auto frame = renderer.render(scene, view, settings, executor);
      if (!frame) return core::fail("frame ", i, ": ", frame.error().message);
      TourRow row{i,
                  nowSec,
                  mode,
                  settings.gaze.positionPx,
                  settings.gaze.valid,
                  meanSamplesPerPixel(*frame, settings.ao, options.size),
                  std::nullopt};
      rowOfExecutedFrame[slot].push_back(rows.size());
      rows.push_back(row);
      collectTimings(slot, executor);
      if (i % options.every == 0 || i == options.frames - 1) {
        char name[64];
        std::snprintf(name, sizeof name, "frame_%04d_%s.png", i, passes::aoModeName(mode));
        if (auto saved = saveDisplay(*frame->display, options.out / name); !saved) return saved;
        ++written;
      }
    }
  }

  const fs::path csv = options.out / "frames.csv";
  if (auto ok = core::writeFileAtomic(csv, tourCsv(rows)); !ok) return ok;
  const TourSummary summary = summariseTour(rows);
  char header[512];
  std::snprintf(header, sizeof header,
                "fovea-walk headless tour: scene \"%s\", camera path \"%s\" (%.1f m, %.1f s), "
                "%d frames at %dx%d, gaze %s",
                scene.name.c_str(), path.name().c_str(), path.lengthM(), path.durationSec(),
                options.frames, options.size.x, options.size.y, gazeInput->describe().c_str());
  const std::string text = describeSummary(summary, header);
  const fs::path summaryFile = options.out / "summary.txt";
  if (auto ok = core::writeFileAtomic(summaryFile, text); !ok) return ok;
  std::printf("%s", text.c_str());
  std::printf("wrote %d PNG frames, %s and %s\n", written, csv.string().c_str(),
              summaryFile.string().c_str());
  return {};
}

}  // namespace fovea::game
