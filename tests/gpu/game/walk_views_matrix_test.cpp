// The walkthrough's frame (FrameRenderer::render, the code path of the
// window and the headless tour) over every debug view × every gaze state ×
// every AO cell the game can reach (and full mode at half rate), two frames
// each at 96 x 54 in the open box: each frame renders, the HUD's mean
// sample count is finite, and the views that stand in for missing data
// show what the frame did (the whole frame white in the ROI of a
// full-quality frame, a history weight of 0 without accumulation) under a
// label that says so. Issue "fovea-walk quits when the ROI view meets a
// full-quality frame".
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "engine/gpu/readback.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/text_label.hpp"
#include "engine/scene/scene_file.hpp"
#include "game/frame_renderer.hpp"
#include "game/walk_options.hpp"
#include "game/walk_scene.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::game {
namespace {

namespace fs = std::filesystem;
using passes::AoEstimator;
using passes::AoMode;

constexpr glm::ivec2 kSize{96, 54};

// The paper's display seen at 96 x 54: every pixel inside the white spot.
foveation::DisplayGeometry paperDisplay() {
  return *foveation::DisplayGeometry::make(51.0, 28.5, 65.0, {1280, 720}, kSize);
}
// Pixels of 1/60 degree (0.1 cm seen from 344 cm, as tests/gpu/foveation's):
// the white spot (E <= 1.36°) is smaller than the 1.6° × 0.9° frame once the
// gaze is at a corner, so the far corner gets fewer samples.
foveation::DisplayGeometry smallPixelDisplay() {
  return *foveation::DisplayGeometry::make(9.6, 5.4, 344.0, kSize, kSize);
}

struct GazeState {
  const char* name;
  foveation::FoveaGaze gaze;
  foveation::DisplayGeometry display;
};

void PrintTo(const GazeState& state, std::ostream* out) { *out << state.name; }

std::vector<GazeState> gazeStates() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<GazeState> states;
  foveation::FoveaGaze valid{.positionPx = {48.0, 27.0}, .valid = true, .adjustment = {}};
  states.push_back({"valid, white spot covers the frame", valid, paperDisplay()});
  foveation::FoveaGaze corner{.positionPx = {93.0, 2.0}, .valid = true, .adjustment = {}};
  states.push_back({"valid, with a periphery", corner, smallPixelDisplay()});
  foveation::FoveaGaze lost{.positionPx = {30.0, 20.0}, .valid = false, .adjustment = {}};
  lost.adjustment.fullQuality = true;
  states.push_back({"lost, full-quality fallback", lost, paperDisplay()});
  foveation::FoveaGaze before{.positionPx = {nan, nan}, .valid = false, .adjustment = {}};
  states.push_back({"before the first sample", before, smallPixelDisplay()});
  foveation::FoveaGaze centre{.positionPx = {48.0, 27.0}, .valid = false, .adjustment = {}};
  centre.adjustment.atScreenCentre = true;
  states.push_back({"centre-foveation fallback", centre, smallPixelDisplay()});
  foveation::FoveaGaze offScreen{.positionPx = {-4000.0, 9000.0}, .valid = true, .adjustment = {}};
  states.push_back({"off the screen", offScreen, smallPixelDisplay()});
  return states;
}

struct AoCell {
  AoMode mode;
  AoEstimator estimator;
  int rate;
};

// What the game's toggles reach (M, E; multirate with the hemisphere only:
// keepAoRunnable), and full mode at half rate, which the node runs.
std::vector<AoCell> aoCells() {
  std::vector<AoCell> cells{{AoMode::off, AoEstimator::hemisphere, 1},
                            {AoMode::multirate, AoEstimator::hemisphere, 1},
                            {AoMode::full, AoEstimator::hemisphere, 2}};
  for (AoEstimator e : {AoEstimator::hemisphere, AoEstimator::gtao})
    for (AoMode m : {AoMode::full, AoMode::gaze}) cells.push_back({m, e, 1});
  return cells;
}

constexpr WalkView kViews[] = {WalkView::final,   WalkView::ao,   WalkView::roi,
                               WalkView::samples, WalkView::rate, WalkView::history};

// Pixel (x, y), top-left origin, RGBA8 read back top row first.
const std::uint8_t* pixel(const std::vector<std::uint8_t>& rgba, int x, int y) {
  return &rgba[(static_cast<std::size_t>(y) * kSize.x + x) * 4];
}

class WalkViewsOverGazeStates : public ::testing::TestWithParam<GazeState> {};

TEST_P(WalkViewsOverGazeStates, EveryViewRendersInEveryAoCell) {
  const GazeState& state = GetParam();
  const fs::path build = FOVEA_BINARY_DIR;
  scene::LoadedScene scene;
  auto loaded = scene::loadScene(fs::path(FOVEA_SOURCE_DIR) / "tests/data/scenes/open_box.json",
                                 build, scene);
  ASSERT_TRUE(loaded) << loaded.error().message;
  const std::vector<NamedCamera> cameras = namedCameras(scene);
  ASSERT_FALSE(cameras.empty());
  FrameRenderer renderer;
  graph::Executor executor(test::glContext().info());
  int frames = 0, labelled = 0;
  for (const AoCell& cell : aoCells())
    for (bool temporal : {false, true})
      for (WalkView view : kViews) {
        passes::DeferredFrameSettings settings;
        settings.ao = walkAoSettings({}, {});
        settings.ao.mode = cell.mode;
        settings.ao.estimator = cell.estimator;
        settings.ao.rate = cell.rate;
        settings.ao.temporal.enabled = temporal;
        settings.display = state.display;
        settings.gaze = state.gaze;
        const FrameView frameView{
            .pose = cameras.front().pose, .size = kSize, .view = view, .showGaze = true};
        SCOPED_TRACE(std::string(state.name) + ", ao " + passes::aoModeName(cell.mode) + " " +
                     passes::aoEstimatorName(cell.estimator) + " rate " +
                     std::to_string(cell.rate) + (temporal ? " temporal" : "") + ", view " +
                     walkViewName(view));
        // Two frames: the second has the first's history.
        for (int f = 0; f < 2; ++f) {
          auto rendered = renderer.render(scene, frameView, settings, executor);
          ASSERT_TRUE(rendered) << rendered.error().message;
          ++frames;
          ASSERT_NE(rendered->display, nullptr);
          EXPECT_EQ(rendered->display->width(), kSize.x);
          EXPECT_EQ(rendered->display->height(), kSize.y);
          EXPECT_TRUE(std::isfinite(meanSamplesPerPixel(*rendered, settings.ao, kSize)));
          const AoMode ran = rendered->outputs.effectiveAo;
          const bool ownData =
              view == WalkView::final || view == WalkView::ao ||
              (view == WalkView::roi && passes::isGazeDependent(ran)) ||
              (view == WalkView::samples && passes::isGazeDependent(ran)) ||
              (view == WalkView::rate && rendered->outputs.rateTiles.valid()) ||
              (view == WalkView::history && rendered->outputs.aoHistoryWeight.valid());
          EXPECT_EQ(rendered->viewNote.empty(), ownData) << rendered->viewNote;
          if (ran == AoMode::off) {
            EXPECT_EQ(ownData, view == WalkView::final || view == WalkView::ao);
            continue;
          }
          if (ownData && view == WalkView::roi &&
              std::string(state.name) == "valid, with a periphery") {
            // The far corner from the gaze (at the top right) lies outside the white spot.
            const auto rgba = gpu::readRgba8(*rendered->display, gpu::RowOrder::topFirst);
            EXPECT_LT(pixel(rgba, 0, kSize.y - 1)[0], 255);
            EXPECT_EQ(pixel(rgba, 80, 10)[0], 255);
          }
          if (ownData) continue;
          ++labelled;
          // The middle of the right edge: right of the label (bottom left)
          // and far from the gaze marker in every state (the off-screen
          // gaze's is not drawn).
          const auto rgba = gpu::readRgba8(*rendered->display, gpu::RowOrder::topFirst);
          const std::uint8_t* corner = pixel(rgba, kSize.x - 1, kSize.y / 2);
          if (view == WalkView::roi) {  // Nmax everywhere: the white spot is the frame
            EXPECT_EQ(corner[0], 255);
            EXPECT_NE(rendered->viewNote.find("everywhere"), std::string::npos);
          }
          if (view == WalkView::history) {  // nothing accumulated: weight 0
            EXPECT_EQ(corner[0], 0);
          }
          // The label's box is in the picture: its top-left margin is dimmed.
          const auto layout = passes::layoutTextLabel(rendered->viewNote, kSize);
          const std::uint8_t* inBox = pixel(rgba, layout.originPx.x, layout.originPx.y);
          if (view == WalkView::roi) {
            EXPECT_EQ(inBox[0], 64);  // white at a quarter
          }
          if (view == WalkView::history) {
            EXPECT_EQ(inBox[0], 0);
          }
        }
      }
  std::printf("%s: %d frames, %d labelled\n", state.name, frames, labelled);
  EXPECT_GT(frames, 0);
}

INSTANTIATE_TEST_SUITE_P(GazeStates, WalkViewsOverGazeStates, ::testing::ValuesIn(gazeStates()),
                         [](const ::testing::TestParamInfo<GazeState>& param) {
                           std::string name;
                           for (const char* c = param.param.name; *c; ++c)
                             if (std::isalnum(static_cast<unsigned char>(*c))) name += *c;
                           return name;
                         });

}  // namespace
}  // namespace fovea::game
