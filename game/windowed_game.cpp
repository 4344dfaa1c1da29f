#include "game/windowed_game.hpp"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <thread>

#include "engine/foveation/display_geometry.hpp"
#include "engine/gpu/debug.hpp"
#include "engine/gpu/readback.hpp"
#include "engine/gpu/window.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"
#include "game/camera_director.hpp"
#include "game/cathedral_props.hpp"
#include "game/collision_mesh.hpp"
#include "game/dwell_objective.hpp"
#include "game/frame_renderer.hpp"
#include "game/gaze_input.hpp"
#include "game/hud.hpp"
#include "game/input_script.hpp"
#include "game/screenshot.hpp"
#include "game/walk_scene.hpp"
#include "game/walker.hpp"

namespace fovea::game {
namespace {

constexpr double kScriptedDtSec = 1.0 / 30.0;
constexpr float kMouseLookRadPerPx = 0.003f;
constexpr float kKeyLookRadPerSec = 1.5f;
constexpr float kCandleReachM = 6.0f;

passes::AoMode nextAoMode(passes::AoMode mode) {
  switch (mode) {
    case passes::AoMode::off: return passes::AoMode::full;
    case passes::AoMode::full: return passes::AoMode::gaze;
    case passes::AoMode::gaze: return passes::AoMode::off;
  }
  return passes::AoMode::gaze;
}

WalkView nextView(WalkView view) {
  switch (view) {
    case WalkView::final: return WalkView::ao;
    case WalkView::ao: return WalkView::roi;
    case WalkView::roi: return WalkView::samples;
    case WalkView::samples: return WalkView::final;
  }
  return WalkView::final;
}

// The scene's active camera, else its first.
const NamedCamera* startCamera(scene::LoadedScene& scene, const std::vector<NamedCamera>& cameras) {
  if (const auto* active = scene.world.tryResource<scene::ActiveCamera>())
    for (std::size_t i = 0; i < cameras.size(); ++i)
      if (scene.cameras[i] == active->entity) return &cameras[i];
  return cameras.empty() ? nullptr : &cameras.front();
}

}  // namespace

core::Result<void> runWindowedGame(const WalkOptions& options) {
  scene::LoadedScene scene;
  if (auto loaded = loadWalkScene(options.scene, options.buildDir, scene); !loaded) return loaded;
  std::optional<InputScript> script;
  if (options.script) {
    auto commands = loadInputScript(*options.script);
    if (!commands) return std::unexpected(commands.error());
    script.emplace(std::move(*commands));
  }

  const std::vector<NamedCamera> cameras = namedCameras(scene);
  const NamedCamera* lens = startCamera(scene, cameras);
  NamedCamera fallback{"origin", {glm::vec3(0, 1.7f, 0), glm::quat(1, 0, 0, 0)}};
  if (!lens) lens = &fallback;
  CollisionMesh collision = CollisionMesh::fromWorld(scene.world, scene.assets);
  Walker walker = Walker::fromPose(lens->pose);
  if (auto settled = walker.settle(collision); !settled)
    return core::fail("camera \"", lens->name, "\": ", settled.error().message);
  CameraDirector director(scene.paths);
  if (options.camera) {
    bool found = false;
    for (std::size_t i = 0; i < scene.paths.size() && !found; ++i)
      if (scene.paths[i].name() == *options.camera) {
        director.cut(static_cast<int>(i) + 1, 0.0);  // from its beginning, nothing to blend from
        found = true;
      }
    for (const NamedCamera& camera : cameras)
      if (!found && camera.name == *options.camera) {
        walker = Walker::fromPose(camera.pose);
        if (auto settled = walker.settle(collision); !settled)
          return core::fail("camera \"", camera.name, "\": ", settled.error().message);
        found = true;
      }
    if (!found) return core::fail("--camera: no camera path or camera \"", *options.camera, "\"");
  }
  CathedralProps props = CathedralProps::find(scene.world);
  // 40 px at 720 rows (about 1.3° on the paper's display), scaled with the window.
  DwellObjective objective(props.candles().size(),
                           {.radiusPx = std::max(8.0, 40.0 * options.size.y / 720.0)});
  std::size_t litSoFar = 0;

  auto window = gpu::Window::create({.title = "fovea-walk",
                                     .size = options.size,
                                     .vsync = options.vsync,
                                     .debugContext = true,
                                     .visible = true});
  if (!window) return std::unexpected(window.error());
  gpu::Window& win = **window;
  gpu::enableDebugOutput();
  std::printf("context: %s\n", gpu::describe(win.info()).c_str());
  if (options.fullscreen) win.toggleFullscreen();
  auto hud = Hud::create(win.handle());
  if (!hud) return std::unexpected(hud.error());
  bool vsync = options.vsync;

  const auto& d = scene.display;
  auto display = foveation::DisplayGeometry::make(
      d.widthCm, d.heightCm, d.distanceCm, d.resolutionPx,
      win.drawableSize().x > 0 ? win.drawableSize() : options.size, "the scene's display");
  if (!display) return std::unexpected(display.error());
  // Scripted runs use a virtual clock: the same script, the same frames.
  const auto started = std::chrono::steady_clock::now();
  double nowSec = 0.0;
  auto steadyNow = [started] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  auto gazeInput = GazeInput::open(
      options.gaze, *display, [&nowSec] { return nowSec; },
      [&win]() -> std::optional<glm::dvec2> { return win.cursorPosition(); });
  if (!gazeInput) return std::unexpected(gazeInput.error());

  graph::Executor executor(win.info());
  FrameRenderer renderer;
  passes::DeferredFrameSettings settings;
  settings.ao.mode = options.ao;
  WalkView view = WalkView::final;
  bool showGaze = false;
  std::map<int, bool> wasDown;
  auto keyDown = [&](int key) { return win.keyDown(key) || (script && script->keyDown(key)); };
  auto pressed = [&](int key) {
    const bool down = keyDown(key);
    const bool edge = down && !wasDown[key];
    wasDown[key] = down;
    return edge;
  };
  std::optional<glm::dvec2> lastCursor;
  int frame = 0, rendered = 0, skipped = 0, screenshots = 0, minimisedUntil = 0;
  double lastTitleSec = 0.0, titleFrames = 0.0, completedAt = -1.0;
  double previousSec = 0.0, previousWallSec = 0.0, meanSamples = 0.0;
  bool screenshotNext = false;
  anim::CameraPose shown = walker.pose();
  std::printf("%s", kWalkHelp);

  while (!win.shouldClose()) {
    win.pollEvents();
    nowSec = script ? frame * kScriptedDtSec : steadyNow();
    const double dt = nowSec - previousSec;
    previousSec = nowSec;
    std::vector<ScriptCommand> due = script ? script->advance(frame) : std::vector<ScriptCommand>{};
    bool quit = false, screenshot = false;
    std::vector<std::string> screenshotPaths, windowshotPaths;
    for (const ScriptCommand& command : due) {
      if (command.kind == ScriptCommand::Kind::quit) quit = true;
      if (command.kind == ScriptCommand::Kind::minimise) minimisedUntil = frame + command.frames;
      if (command.kind == ScriptCommand::Kind::windowshot)
        windowshotPaths.push_back(command.argument);
      if (command.kind == ScriptCommand::Kind::screenshot)
        screenshotPaths.push_back(command.argument);
    }

    // Toggles, on the key's press.
    if (pressed(GLFW_KEY_ESCAPE)) quit = true;
    if (pressed(GLFW_KEY_H)) {
      (*hud)->toggleHelp();
      std::printf("%s", kWalkHelp);
    }
    if (pressed(GLFW_KEY_TAB)) (*hud)->toggleVisible();
    if (pressed(GLFW_KEY_M)) settings.ao.mode = nextAoMode(settings.ao.mode);
    if (pressed(GLFW_KEY_B))
      settings.ao.mode =
          settings.ao.mode == passes::AoMode::gaze ? passes::AoMode::full : passes::AoMode::gaze;
    if (pressed(GLFW_KEY_V)) view = nextView(view);
    if (pressed(GLFW_KEY_G)) showGaze = !showGaze;
    if (pressed(GLFW_KEY_F11)) win.toggleFullscreen();
    if (pressed(GLFW_KEY_F9)) win.setVsync(vsync = !vsync);
    if (pressed(GLFW_KEY_P) || screenshotNext) screenshot = true;
    screenshotNext = false;
    auto& foveation = settings.ao.foveation;
    if (pressed(GLFW_KEY_LEFT_BRACKET) && foveation.maxSamples > foveation.minSamples)
      --foveation.maxSamples;
    if (pressed(GLFW_KEY_RIGHT_BRACKET) && foveation.maxSamples < 64) ++foveation.maxSamples;
    for (int digit = 0; digit <= 9; ++digit)
      if (pressed(GLFW_KEY_0 + digit) && director.select(digit, nowSec, shown))
        std::printf("camera: %s\n", director.describe().c_str());

    // Walking and looking.
    WalkInput input;
    input.move.y = (keyDown(GLFW_KEY_W) || keyDown(GLFW_KEY_UP) ? 1.0f : 0.0f) -
                   (keyDown(GLFW_KEY_S) || keyDown(GLFW_KEY_DOWN) ? 1.0f : 0.0f);
    input.move.x = (keyDown(GLFW_KEY_D) || keyDown(GLFW_KEY_RIGHT) ? 1.0f : 0.0f) -
                   (keyDown(GLFW_KEY_A) || keyDown(GLFW_KEY_LEFT) ? 1.0f : 0.0f);
    input.run = keyDown(GLFW_KEY_LEFT_SHIFT) || keyDown(GLFW_KEY_RIGHT_SHIFT);
    const float keyTurn = kKeyLookRadPerSec * static_cast<float>(std::min(dt, 0.1));
    input.yawDeltaRad =
        ((keyDown(GLFW_KEY_J) ? 1.0f : 0.0f) - (keyDown(GLFW_KEY_L) ? 1.0f : 0.0f)) * keyTurn;
    input.pitchDeltaRad =
        ((keyDown(GLFW_KEY_I) ? 1.0f : 0.0f) - (keyDown(GLFW_KEY_K) ? 1.0f : 0.0f)) * keyTurn;
    const auto cursor = win.cursorPosition();
    if (win.mouseButtonDown(GLFW_MOUSE_BUTTON_RIGHT) && cursor && lastCursor) {
      input.yawDeltaRad -= static_cast<float>(cursor->x - lastCursor->x) * kMouseLookRadPerPx;
      input.pitchDeltaRad -= static_cast<float>(cursor->y - lastCursor->y) * kMouseLookRadPerPx;
    }
    lastCursor = cursor;
    if (director.mode() == 0) walker.update(input, dt, collision);
    shown = director.pose(nowSec, walker.pose());

    props.animate(scene.world, nowSec);
    scene::updateWorldTransforms(scene.world);
    scene::updateWorldBounds(scene.world);

    // A scripted minimise stands in for the 0 × 0 framebuffer of an iconified
    // window (Xvfb has no window manager to iconify with).
    const glm::ivec2 size = frame < minimisedUntil ? glm::ivec2(0) : win.drawableSize();
    if (size.x <= 0 || size.y <= 0) {  // minimised: nothing to draw into
      ++skipped;
      ++frame;
      if (quit) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(16));
      continue;
    }
    const foveation::DisplayGeometry frameDisplay = display->withRenderSize(size);
    settings.gaze = gazeInput->update(nowSec, frameDisplay);

    FrameView frameView;
    frameView.pose = shown;
    frameView.size = size;
    frameView.verticalFovRad = lens->verticalFovRad;
    frameView.nearM = lens->nearM;
    frameView.view = view;
    frameView.showGaze = showGaze;

    // The objective: candles under the gaze for the dwell time light up.
    const float aspect = static_cast<float>(size.x) / static_cast<float>(size.y);
    const glm::mat4 viewProjection =
        scene::reversedZInfinitePerspective(frameView.verticalFovRad, aspect, frameView.nearM) *
        glm::inverse(shown.world());
    // Only candles within reach count: from the door the altar's six are a
    // few pixels apart and one glance would light them all.
    std::vector<std::optional<glm::dvec2>> onScreen;
    for (const Candle& candle : props.candles())
      onScreen.push_back(glm::distance(candle.positionM, shown.position) <= kCandleReachM
                             ? projectToWindow(candle.positionM, viewProjection, size)
                             : std::nullopt);
    for (std::size_t lit :
         objective.update(onScreen, settings.gaze.gazePx, gazeInput->gaze().valid, dt)) {
      props.light(scene.world, lit);
      std::printf("lit %s (%zu of %zu)\n", props.candles()[lit].name.c_str(), ++litSoFar,
                  objective.size());
    }
    if (objective.size() > 0 && objective.complete() && completedAt < 0.0) {
      completedAt = nowSec;
      std::printf("all %zu candles lit in %.1f s\n", objective.size(), completedAt);
    }

    auto rendering = renderer.render(scene, frameView, settings, executor);
    if (!rendering) return core::fail("frame ", frame, ": ", rendering.error().message);
    const gpu::Texture2D* picture = rendering->display;
    const gpu::Framebuffer& source = executor.framebuffer({picture}, nullptr);
    glBlitNamedFramebuffer(source.id(), 0, 0, 0, picture->width(), picture->height(), 0, 0, size.x,
                           size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    if (screenshot) {
      char name[64];
      std::snprintf(name, sizeof name, "fovea-walk-%03d.png", screenshots);
      screenshotPaths.push_back(
          (options.out.empty() ? std::filesystem::current_path() : options.out) / name);
    }
    for (const std::string& path : screenshotPaths) {
      if (auto saved = saveDisplay(*picture, path); !saved) return saved;
      ++screenshots;
      std::printf("screenshot: %s (ao %s, view %s)\n", std::filesystem::absolute(path).c_str(),
                  passes::aoModeName(rendering->outputs.effectiveAo), walkViewName(view));
    }
    // The HUD goes on top in the window only: after the timed graph and the screenshots.
    if (frame % 30 == 0) meanSamples = meanSamplesPerPixel(*rendering, settings.ao, size);
    HudModel model;
    const double wallNow = steadyNow();
    model.frameMs = 1000.0 * (wallNow - previousWallSec);
    previousWallSec = wallNow;
    model.timings = &executor.timings();
    model.settings = &settings;
    model.effectiveAo = rendering->outputs.effectiveAo;
    model.meanSamples = meanSamples;
    model.view = &view;
    model.showGaze = &showGaze;
    model.display = frameDisplay;
    model.gazeSource = gazeInput->describe();
    model.gaze = gazeInput->gaze();
    model.adjustment = gazeInput->adjustment();
    model.camera = director.describe();
    model.candlesLit = objective.litCount();
    model.candles = objective.size();
    model.completedAtSec = completedAt;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, size.x, size.y);
    (*hud)->draw(model);
    if (model.screenshotRequested) screenshotNext = true;
    for (const std::string& path : windowshotPaths) {
      const image::Image8 shot{size.x, size.y, 4,
                               gpu::readWindowRgba8(size, gpu::RowOrder::topFirst)};
      if (auto saved = image::writeImage(path, shot); !saved) return saved;
      std::printf("windowshot: %s (with the HUD)\n", std::filesystem::absolute(path).c_str());
    }
    win.swapBuffers();
    ++rendered;
    ++frame;
    ++titleFrames;

    if (nowSec - lastTitleSec >= 0.5) {
      const gpu::FrameTimings& timings = executor.timings();
      char title[256];
      std::snprintf(title, sizeof title,
                    "fovea-walk  %.0f fps  GPU %.2f ms  AO %s  %s  gaze %s  candles %zu/%zu",
                    titleFrames / (nowSec - lastTitleSec), timings.totalMs(),
                    passes::aoModeName(settings.ao.mode), director.describe().c_str(),
                    gazeInput->gaze().valid ? "valid" : "lost", objective.litCount(),
                    objective.size());
      glfwSetWindowTitle(win.handle(), title);
      lastTitleSec = nowSec;
      titleFrames = 0.0;
    }
    if (quit || (options.frames > 0 && frame >= options.frames)) break;
  }
  std::printf(
      "fovea-walk: %d frames rendered, %d skipped (0x0 framebuffer), %d screenshots, "
      "candles %zu/%zu, GL errors %llu\n",
      rendered, skipped, screenshots, objective.litCount(), objective.size(),
      static_cast<unsigned long long>(gpu::debugErrorCount()));
  return {};
}

}  // namespace fovea::game
