#include "game/soak_schedule.hpp"

#include <string>

namespace fovea::game {

std::vector<AoCell> allAoCells() {
  std::vector<AoCell> cells;
  for (passes::AoEstimator estimator : {passes::AoEstimator::hemisphere, passes::AoEstimator::gtao})
    for (passes::AoMode mode :
         {passes::AoMode::full, passes::AoMode::gaze, passes::AoMode::multirate})
      for (int rate : {1, 2, 4}) {
        cells.push_back({estimator, mode, rate, false, 1});
        cells.push_back({estimator, mode, rate, true, 1});
        cells.push_back({estimator, mode, rate, true, 2});
      }
  return cells;
}

std::string describeAoCell(const AoCell& cell) {
  std::string text = std::string(passes::aoEstimatorName(cell.estimator)) + " " +
                     passes::aoModeName(cell.mode) + " rate " + std::to_string(cell.rate);
  if (cell.temporal) text += cell.frameSampleDivisor > 1 ? " temporal/2" : " temporal";
  return text;
}

passes::GdSsaoSettings applyAoCell(passes::GdSsaoSettings base, const AoCell& cell) {
  base.estimator = cell.estimator;
  base.mode = cell.mode;
  base.rate = cell.rate;
  base.temporal.enabled = cell.temporal;
  base.temporal.frameSampleDivisor = cell.frameSampleDivisor;
  return base;
}

SoakFrame soakFrameAt(int frame, int pathCount) {
  static const std::vector<AoCell> cells = allAoCells();
  static_assert(kSoakCycleFrames > 54 * kSoakFramesPerCell, "the cycle must hold every cell");
  const int inCycle = frame % kSoakCycleFrames;
  const int cellIndex = inCycle / kSoakFramesPerCell;
  if (cellIndex >= static_cast<int>(cells.size())) return {AoCell{}, -1, 0, true};
  return {cells[static_cast<std::size_t>(cellIndex)], cellIndex, cellIndex % pathCount, false};
}

}  // namespace fovea::game
