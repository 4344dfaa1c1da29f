#include "game/windowed_game.hpp"

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "engine/foveation/display_geometry.hpp"
#include "engine/gpu/debug.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/readback.hpp"
#include "engine/gpu/window.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"
#include "game/cathedral_props.hpp"
#include "game/dwell_objective.hpp"
#include "game/frame_renderer.hpp"
#include "game/gaze_input.hpp"
#include "game/hud.hpp"
#include "game/input_script.hpp"
#include "game/player_start.hpp"
#include "game/screen_cover.hpp"
#include "game/screenshot.hpp"
#include "game/walk_input.hpp"
#include "game/walk_toggles.hpp"

namespace fovea::game {
namespace {

namespace fs = std::filesystem;

constexpr double kScriptedDtSec = 1.0 / 30.0;
constexpr float kCandleReachM = 6.0f;

// Scripted runs use a virtual clock: the same script, the same frames.
struct GameClock {
  bool scripted = false;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  double nowSec = 0.0;  // the frame's time, what the gaze device sees
  double wallSec() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }
};

// What the frame's script lines ask for besides keys.
struct ScriptRequests {
  bool quit = false;
  std::vector<fs::path> screenshots, windowshots;
};

// The game in its window, one frame() at a time.
class WindowedGame {
 public:
  WindowedGame(const WalkOptions& options, scene::LoadedScene& scene, InputScript* script,
               Player& player, gpu::Window& window, Hud& hud,
               const foveation::DisplayGeometry& display, GameClock& clock, GazeInput& gaze)
      : options_(options),
        scene_(scene),
        script_(script),
        player_(player),
        window_(window),
        hud_(hud),
        display_(display),
        clock_(clock),
        gaze_(gaze),
        input_(window, script),
        executor_(window.info()),
        props_(CathedralProps::find(scene.world)),
        // 40 px at 720 rows (about 1.3° on the paper's display), scaled with the window.
        objective_(props_.candles().size(),
                   {.radiusPx = std::max(8.0, 40.0 * options.size.y / 720.0)}),
        shown_(player.walker.pose()) {
    toggles_.settings.ao = walkAoSettings(options, scene.ao);
    toggles_.vsync = options.vsync;
  }

  // Runs one frame; false once the game is over.
  core::Result<bool> frame();
  void printSummary() const;

 private:
  ScriptRequests scriptRequests();
  void move(const WalkActions& actions, double dtSec);
  void lightCandlesUnderGaze(const FrameView& view, glm::dvec2 gazePx, double dtSec);
  core::Result<void> saveScreenshots(const RenderedFrame& rendered, bool keyPressed,
                                     std::vector<fs::path> paths);
  void drawHud(const RenderedFrame& rendered, const foveation::DisplayGeometry& frameDisplay,
               const gpu::Framebuffer& screen);
  void updateTitle();

  const WalkOptions& options_;
  scene::LoadedScene& scene_;
  InputScript* script_;
  Player& player_;
  gpu::Window& window_;
  Hud& hud_;
  const foveation::DisplayGeometry& display_;
  GameClock& clock_;
  GazeInput& gaze_;
  WalkInputReader input_;
  graph::Executor executor_;
  FrameRenderer renderer_;
  WalkToggles toggles_;
  CathedralProps props_;
  DwellObjective objective_;
  anim::CameraPose shown_;  // the pose on screen
  int frame_ = 0, rendered_ = 0, skipped_ = 0, screenshots_ = 0, minimisedUntil_ = 0;
  std::size_t litSoFar_ = 0;
  double previousSec_ = 0.0, previousWallSec_ = 0.0, meanSamples_ = 0.0;
  double lastTitleSec_ = 0.0, titleFrames_ = 0.0, completedAt_ = -1.0;
  std::string viewNote_;         // the last frame's, printed when it changes
  bool screenshotNext_ = false;  // the HUD's button, taken on the next frame
};

ScriptRequests WindowedGame::scriptRequests() {
  ScriptRequests requests;
  if (!script_) return requests;
  for (const ScriptCommand& command : script_->advance(frame_)) {
    if (command.kind == ScriptCommand::Kind::quit) requests.quit = true;
    if (command.kind == ScriptCommand::Kind::minimise) minimisedUntil_ = frame_ + command.frames;
    if (command.kind == ScriptCommand::Kind::windowshot)
      requests.windowshots.push_back(scriptOutputPath(command.argument, options_.out));
    if (command.kind == ScriptCommand::Kind::screenshot)
      requests.screenshots.push_back(scriptOutputPath(command.argument, options_.out));
  }
  return requests;
}

void WindowedGame::move(const WalkActions& actions, double dtSec) {
  CameraDirector& director = player_.director;
  for (int camera : actions.cameras)
    if (director.select(camera, clock_.nowSec, shown_))
      std::printf("camera: %s\n", director.describe().c_str());
  if (director.mode() == 0) player_.walker.update(actions.walk, dtSec, player_.collision);
  shown_ = director.pose(clock_.nowSec, player_.walker.pose());
}

// Candles under the gaze for the dwell time light up.
void WindowedGame::lightCandlesUnderGaze(const FrameView& view, glm::dvec2 gazePx, double dtSec) {
  const float aspect = static_cast<float>(view.size.x) / static_cast<float>(view.size.y);
  const glm::mat4 viewProjection =
      scene::reversedZInfinitePerspective(view.verticalFovRad, aspect, view.nearM) *
      glm::inverse(view.pose.world());
  // Only candles within reach count: from the door the altar's six are a
  // few pixels apart and one glance would light them all.
  std::vector<std::optional<glm::dvec2>> onScreen;
  for (const Candle& candle : props_.candles())
    onScreen.push_back(glm::distance(candle.positionM, view.pose.position) <= kCandleReachM
                           ? projectToWindow(candle.positionM, viewProjection, view.size)
                           : std::nullopt);
  for (std::size_t lit : objective_.update(onScreen, gazePx, gaze_.gaze().valid, dtSec)) {
    props_.light(scene_.world, lit);
    std::printf("lit %s (%zu of %zu)\n", props_.candles()[lit].name.c_str(), ++litSoFar_,
                objective_.size());
  }
  if (objective_.size() > 0 && objective_.complete() && completedAt_ < 0.0) {
    completedAt_ = clock_.nowSec;
    std::printf("all %zu candles lit in %.1f s\n", objective_.size(), completedAt_);
  }
}

// The rendered frame without the HUD: P or the HUD's button (numbered files
// in --out), and the script's `screenshot` lines.
core::Result<void> WindowedGame::saveScreenshots(const RenderedFrame& rendered, bool keyPressed,
                                                 std::vector<fs::path> paths) {
  if (keyPressed) {
    char name[64];
    std::snprintf(name, sizeof name, "fovea-walk-%03d.png", screenshots_);
    paths.push_back((options_.out.empty() ? fs::current_path() : options_.out) / name);
  }
  for (const fs::path& path : paths) {
    if (auto saved = saveDisplay(*rendered.display, path); !saved) return saved;
    ++screenshots_;
    std::printf("screenshot: %s (ao %s%s, %s, view %s)\n", fs::absolute(path).c_str(),
                passes::aoModeName(rendered.outputs.effectiveAo),
                toggles_.settings.ao.temporal.enabled ? " temporal" : "",
                passes::aoEstimatorName(toggles_.settings.ao.estimator),
                walkViewName(toggles_.view));
  }
  return {};
}

// The HUD goes on top in the window only: after the timed graph and the screenshots.
void WindowedGame::drawHud(const RenderedFrame& rendered,
                           const foveation::DisplayGeometry& frameDisplay,
                           const gpu::Framebuffer& screen) {
  const glm::ivec2 size{screen.width(), screen.height()};
  if (frame_ % 30 == 0) meanSamples_ = meanSamplesPerPixel(rendered, toggles_.settings.ao, size);
  HudModel model;
  const double wallNow = clock_.wallSec();
  model.frameMs = 1000.0 * (wallNow - previousWallSec_);
  previousWallSec_ = wallNow;
  model.timings = &executor_.timings();
  model.settings = &toggles_.settings;
  model.effectiveAo = rendered.outputs.effectiveAo;
  model.meanSamples = meanSamples_;
  model.view = &toggles_.view;
  model.viewNote = rendered.viewNote;
  model.showGaze = &toggles_.showGaze;
  model.display = frameDisplay;
  model.gazeSource = gaze_.describe();
  model.gaze = gaze_.gaze();
  model.fovea = gaze_.foveaGaze();
  model.camera = player_.director.describe();
  model.candlesLit = objective_.litCount();
  model.candles = objective_.size();
  model.completedAtSec = completedAt_;
  screen.bind();
  hud_.draw(model);
  if (model.screenshotRequested) screenshotNext_ = true;
}

void WindowedGame::updateTitle() {
  ++titleFrames_;
  const double elapsedSec = clock_.nowSec - lastTitleSec_;
  if (elapsedSec < 0.5) return;
  char title[256];
  std::snprintf(title, sizeof title,
                "fovea-walk  %.0f fps  GPU %.2f ms  AO %s %s  %s  gaze %s  candles %zu/%zu",
                titleFrames_ / elapsedSec, executor_.timings().totalMs(),
                passes::aoModeName(toggles_.settings.ao.mode),
                passes::aoEstimatorName(toggles_.settings.ao.estimator),
                player_.director.describe().c_str(), gaze_.gaze().valid ? "valid" : "lost",
                objective_.litCount(), objective_.size());
  window_.setTitle(title);
  lastTitleSec_ = clock_.nowSec;
  titleFrames_ = 0.0;
}

core::Result<bool> WindowedGame::frame() {
  window_.pollEvents();
  clock_.nowSec = clock_.scripted ? frame_ * kScriptedDtSec : clock_.wallSec();
  const double dt = clock_.nowSec - previousSec_;
  previousSec_ = clock_.nowSec;
  const ScriptRequests requests = scriptRequests();
  const WalkActions actions = input_.read(dt);
  applyToggles(actions, toggles_, hud_, window_);
  const bool quit = requests.quit || actions.quit;
  const bool screenshot = actions.screenshot || screenshotNext_;
  screenshotNext_ = false;
  move(actions, dt);
  props_.animate(scene_.world, clock_.nowSec);
  scene::updateWorldTransforms(scene_.world);
  scene::updateWorldBounds(scene_.world);

  // A scripted minimise stands in for the 0 × 0 framebuffer of an iconified
  // window (Xvfb has no window manager to iconify with).
  const glm::ivec2 size = frame_ < minimisedUntil_ ? glm::ivec2(0) : window_.drawableSize();
  if (size.x <= 0 || size.y <= 0) {  // minimised: nothing to draw into
    ++skipped_;
    ++frame_;
    if (!quit) std::this_thread::sleep_for(std::chrono::milliseconds(16));
    return !quit;
  }
  const foveation::DisplayGeometry frameDisplay = display_.withRenderSize(size);
  toggles_.settings.display = frameDisplay;
  toggles_.settings.gaze = gaze_.update(clock_.nowSec);
  const FrameView view{.pose = shown_,
                       .verticalFovRad = player_.lens.verticalFovRad,
                       .nearM = player_.lens.nearM,
                       .size = size,
                       .view = toggles_.view,
                       .showGaze = toggles_.showGaze};
  lightCandlesUnderGaze(view, toggles_.settings.gaze.positionPx, dt);

  const gpu::Framebuffer screen = gpu::Framebuffer::defaultFramebuffer(size.x, size.y);
  auto rendered = renderer_.render(scene_, view, toggles_.settings, executor_, &screen);
  if (!rendered) return core::fail("frame ", frame_, ": ", rendered.error().message);
  if (rendered->viewNote != viewNote_) {  // the console says it once, as the label does
    viewNote_ = rendered->viewNote;
    if (!viewNote_.empty())
      std::printf("view %s: %s\n", walkViewName(toggles_.view), viewNote_.c_str());
  }
  if (auto saved = saveScreenshots(*rendered, screenshot, requests.screenshots); !saved)
    return std::unexpected(saved.error());
  drawHud(*rendered, frameDisplay, screen);
  for (const fs::path& path : requests.windowshots) {
    if (auto saved = saveFramebuffer(screen, path); !saved) return std::unexpected(saved.error());
    std::printf("windowshot: %s (with the HUD: %s)\n", fs::absolute(path).c_str(),
                describeCover(hud_.drawnWindows(), size).c_str());
  }
  window_.swapBuffers();
  ++rendered_;
  ++frame_;
  updateTitle();
  return !quit && !(options_.frames > 0 && frame_ >= options_.frames);
}

void WindowedGame::printSummary() const {
  std::printf(
      "fovea-walk: %d frames rendered, %d skipped (0x0 framebuffer), %d screenshots, "
      "candles %zu/%zu, GL errors %llu\n",
      rendered_, skipped_, screenshots_, objective_.litCount(), objective_.size(),
      static_cast<unsigned long long>(gpu::debugErrorCount()));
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
  auto player = startPlayer(scene, options.camera);
  if (!player) return std::unexpected(player.error());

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

  auto display = walkDisplay(options, scene.display,
                             win.drawableSize().x > 0 ? win.drawableSize() : options.size);
  if (!display) return std::unexpected(display.error());
  if (!options.out.empty()) {  // screenshots and the script's shots go there
    std::error_code error;
    fs::create_directories(options.out, error);
    if (error) return core::fail("--out ", options.out.string(), ": ", error.message());
  }
  GameClock clock{.scripted = script.has_value()};
  auto gaze = GazeInput::open(
      options.gaze, *display, [&clock] { return clock.nowSec; },
      [&win]() -> std::optional<glm::dvec2> { return win.cursorPosition(); });
  if (!gaze) return std::unexpected(gaze.error());

  WindowedGame game(options, scene, script ? &*script : nullptr, *player, win, **hud, *display,
                    clock, *gaze);
  std::printf("%s", kWalkHelp);
  while (!win.shouldClose()) {
    auto more = game.frame();
    if (!more) return std::unexpected(more.error());
    if (!*more) break;
  }
  game.printSummary();
  return {};
}

}  // namespace fovea::game
