#pragma once
// What the soak run (game/soak_run.hpp) renders at each frame: the AO cell,
// the camera path and the moment on it. The run is a repeating cycle of
// kSoakCycleFrames frames:
//
//   frames 0 … 215    every AO cell of the node (54: estimator × mode × rate
//                     × temporal, engine/passes/ao_plan.hpp) for 4 frames,
//                     each cell on the next camera path in turn, the camera
//                     and the scene moving; the first cycle compiles every
//                     shader the cells need (programs compile on first use)
//   frames 216 … 249  the checkpoint block: full-mode hemisphere AO at rate
//                     1 without accumulation, camera and scene held still at
//                     the first path's start
//
// The checkpoint block's frames do not depend on the gaze or on where the
// camera was, and they last far longer than the 3 frames after which the
// graph's texture pool and framebuffer cache let go of what the other cells
// used, so the live GL objects after any cycle's end are the same set unless
// something leaks. The soak compares them at two cycle ends.
#include <vector>

#include "engine/passes/gd_ssao.hpp"

namespace fovea::game {

inline constexpr int kSoakFramesPerCell = 4;
inline constexpr int kSoakCycleFrames = 250;

struct AoCell {
  passes::AoEstimator estimator = passes::AoEstimator::hemisphere;
  passes::AoMode mode = passes::AoMode::full;
  int rate = 1;
  bool temporal = false;
  int frameSampleDivisor = 1;  // with temporal: 1 or 2
};

// The node's 54 cells, in ao_cells_test.cpp's order.
std::vector<AoCell> allAoCells();
// "gtao multirate rate 2 temporal/2"
std::string describeAoCell(const AoCell& cell);
// `base` (the walk's AO: radius, intensity, tuning) with the cell's axes set.
passes::GdSsaoSettings applyAoCell(passes::GdSsaoSettings base, const AoCell& cell);

struct SoakFrame {
  AoCell cell;
  int cellIndex = -1;  // into allAoCells(); -1 in the checkpoint block
  int pathIndex = 0;   // into the scene's camera paths
  bool held = false;   // checkpoint block: camera and scene at the first path's start
};

// Frame `frame`'s cell and camera, for a scene with `pathCount` ≥ 1 paths.
SoakFrame soakFrameAt(int frame, int pathCount);

}  // namespace fovea::game
