#include "engine/gaze/synthetic_observer.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/common.hpp>

#include "engine/core/result.hpp"

namespace fovea::gaze {
namespace {

// Minimum-jerk position profile, 0 -> 1 over tau in [0, 1].
double minimumJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

}  // namespace

SyntheticObserver::SyntheticObserver(const foveation::DisplayGeometry& display,
                                     SyntheticObserverSettings settings, double startSec)
    : display_(display), settings_(settings), random_(settings.seed), startSec_(startSec) {
  assert(settings_.rateHz > 0.0);
  const glm::dvec2 size(display_.renderPx);
  const double margin = settings_.marginFraction;
  fixationPx_ = {random_.uniform(margin, 1.0 - margin) * size.x,
                 random_.uniform(margin, 1.0 - margin) * size.y};
  saccadeEndSec_ = startSec_;  // the first fixation starts at once
  planNextFixationAndSaccade();
}

void SyntheticObserver::planNextFixationAndSaccade() {
  const auto& s = settings_;
  fixationStartSec_ = saccadeEndSec_;
  const double fixationSec = random_.uniform(s.fixationMinSec, s.fixationMaxSec);
  saccadeStartSec_ = fixationStartSec_ + fixationSec;
  blinkStartSec_ = blinkEndSec_ = -std::numeric_limits<double>::infinity();
  if (random_.uniform() < s.blinkProbability) {
    const double blinkSec = std::min(random_.uniform(s.blinkMinSec, s.blinkMaxSec), fixationSec);
    blinkStartSec_ = fixationStartSec_ + random_.uniform(0.0, fixationSec - blinkSec);
    blinkEndSec_ = blinkStartSec_ + blinkSec;
  }
  // Pick a direction that keeps the landing point inside the margin; the
  // pixel distance for the amplitude uses the local pixels per degree.
  const glm::dvec2 size(display_.renderPx);
  const glm::dvec2 low = size * s.marginFraction, high = size * (1.0 - s.marginFraction);
  const double amplitudeDeg = random_.uniform(s.saccadeMinDeg, s.saccadeMaxDeg);
  const double distancePx = amplitudeDeg * display_.pixelsPerDegree(fixationPx_);
  glm::dvec2 target = fixationPx_;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const double angle = random_.uniform(0.0, 2.0 * std::numbers::pi);
    target = fixationPx_ + distancePx * glm::dvec2(std::cos(angle), std::sin(angle));
    if (target.x >= low.x && target.x <= high.x && target.y >= low.y && target.y <= high.y) break;
  }
  target = glm::clamp(target, low, high);
  targetPx_ = target;
  const double actualDeg = std::max(display_.eccentricityDeg(fixationPx_, targetPx_), 0.1);
  const double peakDegPerSec =
      s.mainSequenceV0DegPerSec * (1.0 - std::exp(-actualDeg / s.mainSequenceCDeg));
  saccadeEndSec_ = saccadeStartSec_ + 1.875 * actualDeg / peakDegPerSec;
}

double SyntheticObserver::nextTimeSec() const {
  return startSec_ + double(index_) / settings_.rateHz;
}

glm::dvec2 SyntheticObserver::positionAt(double timeSec, ObserverTruth& truth) const {
  if (timeSec < saccadeStartSec_) {
    truth = (timeSec >= blinkStartSec_ && timeSec < blinkEndSec_) ? ObserverTruth::blink
                                                                  : ObserverTruth::fixation;
    return fixationPx_;
  }
  truth = ObserverTruth::saccade;
  const double tau = (timeSec - saccadeStartSec_) / (saccadeEndSec_ - saccadeStartSec_);
  return fixationPx_ + (targetPx_ - fixationPx_) * minimumJerk(tau);
}

ObservedSample SyntheticObserver::next() {
  const double timeSec = nextTimeSec();
  ++index_;
  while (timeSec >= saccadeEndSec_) {
    fixationPx_ = targetPx_;
    planNextFixationAndSaccade();
  }
  ObservedSample observed;
  observed.truePx = positionAt(timeSec, observed.truth);
  GazeSample& sample = observed.sample;
  sample.timeSec = timeSec;
  sample.source = GazeSource::synthetic;
  const double jitterPx = settings_.jitterDeg * display_.pixelsPerDegree(observed.truePx);
  const glm::dvec2 jitter(random_.normal() * jitterPx, random_.normal() * jitterPx);
  if (observed.truth == ObserverTruth::blink) {
    sample.positionPx = {0.0, 0.0};  // what trackers report while the pupil is hidden
    sample.valid = false;
    sample.confidence = 0.0f;
  } else {
    sample.positionPx = observed.truePx + jitter + settings_.calibrationOffsetPx;
    sample.valid = true;
    sample.confidence = 1.0f;
  }
  return observed;
}

SyntheticGazeDevice::SyntheticGazeDevice(const foveation::DisplayGeometry& display,
                                         SyntheticObserverSettings settings, Clock clock)
    : observer_(display, settings, clock()), clock_(std::move(clock)) {}

void SyntheticGazeDevice::poll(std::vector<GazeSample>& out) {
  constexpr double kMaxPerPoll = 4096;
  const double now = clock_();
  // How many samples are due (those at or before now), give or take rounding.
  const double pending =
      std::floor((now - observer_.nextTimeSec()) * observer_.settings().rateHz) + 1.0;
  // A stalled frame loop: skip the oldest samples, like a full queue would.
  for (double skip = pending - kMaxPerPoll; skip > 0; --skip) {
    observer_.next();
    ++stats_.dropped;
  }
  while (observer_.nextTimeSec() <= now) {
    out.push_back(observer_.next().sample);
    ++stats_.samples;
  }
}

std::string SyntheticGazeDevice::describe() const {
  return core::concat("synthetic seed ", observer_.settings().seed, " at ",
                      observer_.settings().rateHz, " Hz");
}

}  // namespace fovea::gaze
