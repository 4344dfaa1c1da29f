#include "engine/gaze/calibration_check.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::gaze {

double suggestedCalibrationScale(double meanErrorDeg, double displayLimitCpd, double e1Cpd,
                                 double e2Deg) {
  const double whiteSpotDeg = std::max(e2Deg * (e1Cpd / displayLimitCpd - 1.0), 0.0);
  const double scale =
      displayLimitCpd / e1Cpd * (1.0 + (whiteSpotDeg + std::max(meanErrorDeg, 0.0)) / e2Deg);
  return std::isfinite(scale) ? std::max(1.0, scale) : 1.0;
}

CalibrationCheck::CalibrationCheck(const foveation::DisplayGeometry& display, double startSec,
                                   CalibrationCheckSettings settings)
    : display_(display),
      settings_(settings),
      startSec_(startSec),
      targets_(targets(display, settings.marginFraction)) {}

std::array<glm::dvec2, 9> CalibrationCheck::targets(const foveation::DisplayGeometry& display,
                                                    double marginFraction) {
  const double fractions[3] = {marginFraction, 0.5, 1.0 - marginFraction};
  std::array<glm::dvec2, 9> points{};
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column)
      points[row * 3 + column] =
          glm::dvec2(fractions[column], fractions[row]) * glm::dvec2(display.renderPx);
  return points;
}

double CalibrationCheck::endSec() const {
  return startSec_ + 9.0 * (settings_.settleSec + settings_.collectSec);
}

int CalibrationCheck::targetIndexAt(double timeSec) const {
  const double elapsed = timeSec - startSec_;
  if (!(elapsed >= 0.0)) return 0;  // before the start (or NaN): the first target
  const int index = int(elapsed / (settings_.settleSec + settings_.collectSec));
  return index < 9 ? index : -1;
}

void CalibrationCheck::addSamples(std::span<const GazeSample> samples) {
  const double slot = settings_.settleSec + settings_.collectSec;
  for (const GazeSample& sample : samples) {
    if (!sample.valid || !std::isfinite(sample.positionPx.x) || !std::isfinite(sample.positionPx.y))
      continue;
    const double elapsed = sample.timeSec - startSec_;
    if (!(elapsed >= 0.0)) continue;
    const int index = int(elapsed / slot);
    if (index >= 9 || elapsed - index * slot < settings_.settleSec) continue;
    sums_[index] += sample.positionPx;
    ++counts_[index];
  }
}

core::Result<CalibrationResult> CalibrationCheck::result() const {
  std::string missing;
  for (int i = 0; i < 9; ++i)
    if (counts_[i] == 0) missing += core::concat(missing.empty() ? "" : ", ", i + 1);
  if (!missing.empty())
    return core::fail("calibration check: no valid gaze sample while target(s) ", missing,
                      " of 9 were shown (expected some; is the tracker tracking?)");
  CalibrationResult result;
  result.targetsPx = targets_;
  for (int i = 0; i < 9; ++i) {
    result.meanGazePx[i] = sums_[i] / double(counts_[i]);
    result.errorDeg[i] = display_.eccentricityDeg(result.meanGazePx[i], targets_[i]);
    result.meanErrorDeg += result.errorDeg[i] / 9.0;
    result.maxErrorDeg = std::max(result.maxErrorDeg, result.errorDeg[i]);
  }
  result.displayLimitCpd = 0.5 * display_.pixelsPerDegree(display_.centrePx());
  result.suggestedScale = suggestedCalibrationScale(result.meanErrorDeg, result.displayLimitCpd,
                                                    settings_.e1Cpd, settings_.e2Deg);
  return result;
}

}  // namespace fovea::gaze
