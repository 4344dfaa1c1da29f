// The soak's cycle (game/soak_schedule.hpp): every one of the node's 54 AO
// cells in the first cycle, each on a camera path in turn, and a checkpoint
// block at every cycle's end long enough for the graph's pools to let go of
// the other cells' textures (3 frames unused), the same at every cycle.
#include "game/soak_schedule.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

using namespace fovea;
using namespace fovea::game;

TEST(SoakSchedule, TheFirstCycleRendersEveryCellOnEveryPathInTurn) {
  const std::vector<AoCell> cells = allAoCells();
  ASSERT_EQ(cells.size(), 54u);
  std::set<std::string> names;
  for (const AoCell& cell : cells) names.insert(describeAoCell(cell));
  EXPECT_EQ(names.size(), 54u) << "every cell is a different one";

  std::set<int> seen;
  std::set<int> paths;
  for (int frame = 0; frame < kSoakCycleFrames; ++frame) {
    const SoakFrame at = soakFrameAt(frame, 3);
    if (at.cellIndex >= 0) seen.insert(at.cellIndex);
    paths.insert(at.pathIndex);
  }
  EXPECT_EQ(seen.size(), 54u);
  EXPECT_EQ(paths, (std::set<int>{0, 1, 2}));
}

TEST(SoakSchedule, EveryCycleEndsInTheSameHeldGazeFreeBlock) {
  const int blockFrames = kSoakCycleFrames - 54 * kSoakFramesPerCell;
  EXPECT_GT(blockFrames, 3) << "the pools keep a texture 3 frames after its last use";
  for (int cycle : {0, 3, 39}) {
    for (int k = 1; k <= blockFrames; ++k) {
      const SoakFrame at = soakFrameAt((cycle + 1) * kSoakCycleFrames - k, 3);
      EXPECT_TRUE(at.held);
      EXPECT_EQ(at.cellIndex, -1);
      EXPECT_EQ(at.pathIndex, 0);
      EXPECT_EQ(at.cell.mode, passes::AoMode::full);
      EXPECT_EQ(at.cell.rate, 1);
      EXPECT_FALSE(at.cell.temporal);
    }
  }
}

TEST(SoakSchedule, ACellSetsOnlyItsAxes) {
  passes::GdSsaoSettings base;
  base.radiusM = 0.75f;
  const AoCell cell{passes::AoEstimator::gtao, passes::AoMode::multirate, 2, true, 2};
  const passes::GdSsaoSettings set = applyAoCell(base, cell);
  EXPECT_EQ(set.estimator, passes::AoEstimator::gtao);
  EXPECT_EQ(set.mode, passes::AoMode::multirate);
  EXPECT_EQ(set.rate, 2);
  EXPECT_TRUE(set.temporal.enabled);
  EXPECT_EQ(set.temporal.frameSampleDivisor, 2);
  EXPECT_EQ(set.radiusM, 0.75f);
  EXPECT_EQ(describeAoCell(cell), "gtao multirate rate 2 temporal/2");
}
