// The synthetic observer's scan path checked against the model it claims:
// fixation durations, the main sequence, jitter, blinks, offset, rate.
#include "engine/gaze/synthetic_observer.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace fovea::gaze {
namespace {

const foveation::DisplayGeometry display = foveation::DisplayGeometry::paper();

std::vector<ObservedSample> observe(SyntheticObserverSettings settings, double seconds) {
  SyntheticObserver observer(display, settings);
  std::vector<ObservedSample> samples;
  while (observer.nextTimeSec() < seconds) samples.push_back(observer.next());
  return samples;
}

// Runs of equal truth, as [first, last] sample indices, with blinks counted as fixation.
struct Run {
  bool saccade;
  size_t first, last;
};
std::vector<Run> runs(const std::vector<ObservedSample>& samples) {
  std::vector<Run> result;
  for (size_t i = 0; i < samples.size(); ++i) {
    const bool saccade = samples[i].truth == ObserverTruth::saccade;
    if (result.empty() || result.back().saccade != saccade)
      result.push_back({saccade, i, i});
    else
      result.back().last = i;
  }
  return result;
}

TEST(SyntheticObserver, SameSeedSamePathAndExactRate) {
  SyntheticObserverSettings settings;
  settings.seed = 7;
  settings.rateHz = 300;
  const auto a = observe(settings, 2.0), b = observe(settings, 2.0);
  ASSERT_EQ(a.size(), 600u);
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].sample, b[i].sample);
    ASSERT_EQ(a[i].sample.timeSec, double(i) / 300.0);
  }
  settings.seed = 8;
  EXPECT_NE(observe(settings, 2.0)[100].sample, a[100].sample);
}

TEST(SyntheticObserver, FixationsLast200To400Ms) {
  SyntheticObserverSettings settings;
  settings.rateHz = 1000;
  const auto samples = observe(settings, 30.0);
  const auto all = runs(samples);
  int fixations = 0;
  for (size_t r = 1; r + 1 < all.size(); ++r) {  // whole runs only
    if (all[r].saccade) continue;
    const double seconds = double(all[r].last - all[r].first + 1) / 1000.0;
    EXPECT_GE(seconds, 0.2 - 0.0011);
    EXPECT_LE(seconds, 0.4 + 0.0011);
    ++fixations;
  }
  EXPECT_GT(fixations, 60);
}

TEST(SyntheticObserver, SaccadesFollowTheMainSequence) {
  SyntheticObserverSettings settings;
  settings.rateHz = 1000;
  settings.jitterDeg = 0.0;
  const auto samples = observe(settings, 30.0);
  const auto all = runs(samples);
  int saccades = 0;
  for (size_t r = 1; r + 1 < all.size(); ++r) {
    if (!all[r].saccade) continue;
    // The fixation before and after give the exact amplitude.
    const glm::dvec2 from = samples[all[r].first - 1].truePx, to = samples[all[r].last + 1].truePx;
    const double amplitudeDeg = display.eccentricityDeg(from, to);
    double peak = 0.0;
    for (size_t i = all[r].first - 1; i <= all[r].last; ++i)
      peak =
          std::max(peak, display.eccentricityDeg(samples[i].truePx, samples[i + 1].truePx) / 0.001);
    // Main sequence V = 600 (1 - exp(-A / 12)); sampled at 1 kHz the peak is within a few %.
    const double expected = 600.0 * (1.0 - std::exp(-amplitudeDeg / 12.0));
    EXPECT_NEAR(peak, expected, 0.05 * expected) << "amplitude " << amplitudeDeg;
    EXPECT_GE(amplitudeDeg, 0.5);
    EXPECT_LE(amplitudeDeg, 15.5);
    ++saccades;
  }
  EXPECT_GT(saccades, 60);
}

TEST(SyntheticObserver, JitterBlinksAndCalibrationOffset) {
  SyntheticObserverSettings settings;
  settings.rateHz = 500;
  settings.blinkProbability = 0.3;
  settings.calibrationOffsetPx = {12.0, -7.0};
  const auto samples = observe(settings, 40.0);
  glm::dvec2 sum{};
  double squares = 0.0;
  int count = 0, invalid = 0;
  for (const auto& s : samples) {
    if (s.truth == ObserverTruth::blink) {
      EXPECT_FALSE(s.sample.valid);
      ++invalid;
      continue;
    }
    EXPECT_TRUE(s.sample.valid);
    if (s.truth != ObserverTruth::fixation) continue;
    const glm::dvec2 error = s.sample.positionPx - s.truePx;
    sum += error;
    const glm::dvec2 noise = error - settings.calibrationOffsetPx;
    squares += (noise.x * noise.x + noise.y * noise.y) / 2.0;
    ++count;
  }
  EXPECT_NEAR(sum.x / count, 12.0, 0.05);
  EXPECT_NEAR(sum.y / count, -7.0, 0.05);
  // 0.02 deg at ~28.5 px/deg = 0.57 px per axis.
  const double ppd = display.pixelsPerDegree(display.centrePx());
  EXPECT_NEAR(std::sqrt(squares / count) / ppd, 0.02, 0.002);
  // Blinks: 30 % of ~130 fixations, 100-200 ms each, at 500 Hz: 50-100 samples each.
  EXPECT_GT(invalid, 20 * 50);
  EXPECT_LT(invalid, 60 * 100);
}

TEST(SyntheticObserver, DeviceHandsOutSamplesByTheClock) {
  double now = 10.0;
  SyntheticObserverSettings settings;
  settings.rateHz = 100;
  SyntheticGazeDevice device(display, settings, [&] { return now; });
  std::vector<GazeSample> out;
  device.poll(out);
  EXPECT_EQ(out.size(), 1u);  // the sample at the start time
  now = 10.5;
  device.poll(out);
  EXPECT_EQ(out.size(), 51u);
  EXPECT_DOUBLE_EQ(out.back().timeSec, 10.5);
  now = 10.0 + 3600.0;  // a stalled loop: bounded, the rest dropped
  out.clear();
  device.poll(out);
  EXPECT_GE(out.size(), 4096u);  // 4096, or one more when rounding puts one more in
  EXPECT_LE(out.size(), 4097u);
  EXPECT_EQ(device.stats().dropped + out.size() + 51u, 360001u);  // samples 0 .. 360000
}

}  // namespace
}  // namespace fovea::gaze
