// Filters: I-VT against the synthetic observer's known saccades, stiff input
// (never NaN), hold-then-lost, and the latency each filter adds to a step.
#include "engine/gaze/gaze_filter.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "engine/gaze/fovea_widening.hpp"
#include "engine/gaze/gaze_tracker.hpp"
#include "engine/gaze/synthetic_observer.hpp"

namespace fovea::gaze {
namespace {

const foveation::DisplayGeometry display = foveation::DisplayGeometry::paper();

void expectFinite(const Gaze& gaze, const char* what) {
  ASSERT_TRUE(std::isfinite(gaze.positionPx.x) && std::isfinite(gaze.positionPx.y)) << what;
  ASSERT_TRUE(std::isfinite(gaze.velocityDegPerSec)) << what;
  ASSERT_TRUE(std::isfinite(gaze.ageSec) && gaze.ageSec >= 0.0) << what;
}

GazeSample valid(double t, glm::dvec2 p) { return {t, p, true, 1.0f, GazeSource::synthetic}; }

struct Agreement {
  double sampleAgreement;  // fraction of valid samples labelled like the truth
  double saccadesFound;    // fraction of known saccades with at least one saccade label
  int saccades;
};

Agreement ivtAgreement(double rateHz, std::uint64_t seed) {
  SyntheticObserverSettings settings;
  settings.rateHz = rateHz;
  settings.seed = seed;
  SyntheticObserver observer(display, settings);
  IvtClassifier ivt(display, {});
  int agree = 0, total = 0, saccades = 0, found = 0;
  bool inSaccade = false, hit = false;
  while (observer.nextTimeSec() < 60.0) {
    const ObservedSample s = observer.next();
    const bool trueSaccade = s.truth == ObserverTruth::saccade;
    if (trueSaccade && !inSaccade) hit = false;
    if (!trueSaccade && inSaccade) {
      ++saccades;
      found += hit;
    }
    inSaccade = trueSaccade;
    if (!s.sample.valid) continue;
    const bool labelled = ivt.classify(s.sample.timeSec, s.sample.positionPx).saccade;
    hit = hit || (trueSaccade && labelled);
    agree += labelled == trueSaccade;
    ++total;
  }
  return {double(agree) / total, double(found) / saccades, saccades};
}

TEST(Ivt, AgreesWithTheSyntheticObserversKnownSaccades) {
  for (double rate : {250.0, 500.0, 1000.0}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Agreement a = ivtAgreement(rate, seed);
      std::printf(
          "I-VT at %4.0f Hz, seed %d: %.2f %% of samples agree, %.1f %% of %d saccades found\n",
          rate, int(seed), 100.0 * a.sampleAgreement, 100.0 * a.saccadesFound, a.saccades);
      EXPECT_GE(a.sampleAgreement, 0.95) << rate << " Hz";
      EXPECT_GE(a.saccadesFound, 0.95) << rate << " Hz";
    }
  }
}

TEST(Ivt, VelocityOfAKnownMotion) {
  // 250 Hz, moving 1 px per sample horizontally through the centre:
  // 250 px/s x 0.0351212 deg/px = 8.78 deg/s (fixation).
  IvtClassifier ivt(display, {});
  IvtClassifier::Label label;
  for (int i = 0; i < 20; ++i) label = ivt.classify(i / 250.0, {630.0 + i, 360.0});
  // Last step 648 -> 649 px: (atan(9w/65) - atan(8w/65)) x 250 = 8.7800641 deg/s.
  EXPECT_NEAR(label.velocityDegPerSec, 8.7800641, 1e-5);
  EXPECT_FALSE(label.saccade);
  // 10 px per sample; the last step, 730 -> 740 px, spans
  // atan(100 w / 65) - atan(90 w / 65) = 0.350024 deg (w = 51/1280 cm): 87.506 deg/s.
  for (int i = 20; i < 30; ++i) label = ivt.classify(i / 250.0, {650.0 + (i - 20) * 10.0, 360.0});
  EXPECT_NEAR(label.velocityDegPerSec, 87.5060153, 1e-5);
  EXPECT_TRUE(label.saccade);
}

TEST(GazeFilter, StiffInputNeverGivesNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (bool oneEuro : {false, true}) {
    GazeFilterSettings settings;
    settings.oneEuro = oneEuro;
    GazeFilter filter(display, settings);
    double frame = 0.0;
    const auto run = [&](std::vector<GazeSample> samples, const char* what) {
      frame += 1.0 / 60.0;
      const Gaze g = filter.update(samples, frame);
      expectFinite(g, what);
      return g;
    };
    // Duplicate timestamps / dt = 0: 50 samples at one time, different places.
    std::vector<GazeSample> burst;
    for (int i = 0; i < 50; ++i) burst.push_back(valid(0.01, {600.0 + i, 300.0}));
    Gaze g = run(burst, "burst of 50 at dt = 0");
    EXPECT_NEAR(g.positionPx.x, 624.5, 1e-9);  // their mean
    // Timestamps going backwards: dropped and counted.
    const auto rejectedBefore = filter.counters().rejectedSamples;
    g = run({valid(0.02, {700, 300}), valid(0.015, {9000, 9000}), valid(0.02, {700, 300})},
            "backwards");
    EXPECT_EQ(filter.counters().rejectedSamples, rejectedBefore + 1);
    EXPECT_LT(g.positionPx.x, 701.0);
    // NaN and infinite times and positions, huge positions.
    g = run({valid(nan, {1, 1}),
             valid(inf, {1, 1}),
             valid(0.03, {nan, 1}),
             valid(0.03, {inf, 2}),
             valid(0.03, {1e300, -1e300}),
             {0.03, {nan, nan}, false, 0.0f, GazeSource::trace}},
            "non-finite");
    // Bursts of 50 samples a frame with many at the same time, at 1 kHz.
    for (int f = 0; f < 30; ++f) {
      std::vector<GazeSample> samples;
      for (int i = 0; i < 50; ++i)
        samples.push_back(
            valid(0.1 + f * 0.05 + (i / 5) * 0.001, {640.0 + 100 * std::sin(f + i), 360.0}));
      run(samples, "1 kHz bursts");
    }
    // Empty frames and a long gap: hold, then lost; still finite.
    frame = 2.0;  // after the last sample
    for (int f = 0; f < 30; ++f) g = run({}, "empty");
    EXPECT_EQ(g.state, GazeState::lost);
    EXPECT_FALSE(g.valid);
  }
}

TEST(GazeFilter, StreamsAt30HzAnd1kHzStayFiniteAndFollowTheEye) {
  for (double rate : {30.0, 250.0, 1000.0}) {
    for (bool oneEuro : {false, true}) {
      SyntheticObserverSettings settings;
      settings.rateHz = rate;
      SyntheticObserver observer(display, settings);
      GazeFilterSettings filterSettings;
      filterSettings.oneEuro = oneEuro;
      GazeFilter filter(display, filterSettings);
      double sumErrorDeg = 0.0;
      int fixationFrames = 0;
      ObservedSample last{};
      for (int frame = 1; frame <= 600; ++frame) {
        const double frameTime = frame / 60.0;
        std::vector<GazeSample> samples;
        while (observer.nextTimeSec() <= frameTime) {
          last = observer.next();
          samples.push_back(last.sample);
        }
        const Gaze g = filter.update(samples, frameTime);
        expectFinite(g, "stream");
        if (g.valid && g.state == GazeState::fixation && last.truth == ObserverTruth::fixation) {
          sumErrorDeg += display.eccentricityDeg(g.positionPx, last.truePx);
          ++fixationFrames;
        }
      }
      const double meanError = sumErrorDeg / fixationFrames;
      std::printf("%4.0f Hz %s: mean error in fixation frames %.3f deg over %d frames\n", rate,
                  oneEuro ? "+1euro" : "pooled", meanError, fixationFrames);
      EXPECT_LT(meanError, 0.5);
    }
  }
}

TEST(GazeFilter, HoldsThroughABlinkThenLost) {
  GazeFilterSettings settings;
  settings.holdInvalidSec = 0.2;
  GazeFilter filter(display, settings);
  Gaze g = filter.update(std::vector{valid(1.0, {100, 200})}, 1.0);
  EXPECT_TRUE(g.valid);
  EXPECT_EQ(g.state, GazeState::fixation);
  const std::vector<GazeSample> blink{{1.1, {0, 0}, false, 0.0f, GazeSource::opengaze}};
  g = filter.update(blink, 1.15);
  EXPECT_TRUE(g.valid);  // held
  EXPECT_EQ(g.positionPx, glm::dvec2(100, 200));
  EXPECT_NEAR(g.ageSec, 0.15, 1e-12);
  g = filter.update({}, 1.25);
  EXPECT_FALSE(g.valid);
  EXPECT_EQ(g.state, GazeState::lost);
  EXPECT_EQ(g.positionPx, glm::dvec2(100, 200));
  EXPECT_EQ(filter.counters().losses, 1u);
  g = filter.update(std::vector{valid(1.3, {300, 200})}, 1.3);
  EXPECT_TRUE(g.valid);
  EXPECT_EQ(g.state, GazeState::fixation);
  EXPECT_EQ(g.positionPx, glm::dvec2(300, 200));
}

// Frames at 60 Hz; the eye steps by 10 deg at stepSec (a 250 Hz tracker,
// no jitter). Returns the time from the step until the output is within
// 0.5 deg of the new place, averaged over 40 step phases.
double stepLatencyMs(const GazeFilterSettings& settings, bool rawNewest) {
  const glm::dvec2 before{640.0 - 142.4, 360.0}, after{640.0 + 142.4, 360.0};  // ~10 deg apart
  double total = 0.0;
  constexpr int kPhases = 40;
  for (int phase = 0; phase < kPhases; ++phase) {
    GazeFilter filter(display, settings);
    const double stepSec = 1.0 + phase / (60.0 * kPhases);
    int sample = 0;
    for (int frame = 1;; ++frame) {
      const double frameTime = frame / 60.0;
      std::vector<GazeSample> samples;
      for (; sample / 250.0 <= frameTime; ++sample) {
        const double t = sample / 250.0;
        samples.push_back(valid(t, t < stepSec ? before : after));
      }
      const Gaze g = filter.update(samples, frameTime);
      const glm::dvec2 shown = rawNewest ? samples.back().positionPx : g.positionPx;
      if (frameTime > stepSec && display.eccentricityDeg(shown, after) < 0.5) {
        total += frameTime - stepSec;
        break;
      }
    }
  }
  return 1000.0 * total / kPhases;
}

TEST(GazeFilter, LatencyAddedToAStepIsMeasured) {
  GazeFilterSettings paper;
  paper.poolSinceStateChange = false;
  GazeFilterSettings pooled;  // default: pool since the last state change
  GazeFilterSettings euro = pooled;
  euro.oneEuro = true;
  GazeFilterSettings euroPaper = paper;
  euroPaper.oneEuro = true;
  const double raw = stepLatencyMs(pooled, true);
  const double paperMs = stepLatencyMs(paper, false);
  const double pooledMs = stepLatencyMs(pooled, false);
  const double euroMs = stepLatencyMs(euro, false);
  const double euroPaperMs = stepLatencyMs(euroPaper, false);
  std::printf("step of 10 deg, 250 Hz tracker, 60 Hz frames; time until within 0.5 deg:\n");
  std::printf("  newest raw sample               %6.2f ms (the frame's own delay)\n", raw);
  std::printf("  pooling over the frame (paper)  %6.2f ms  (+%.2f ms)\n", paperMs, paperMs - raw);
  std::printf("  pooling since state change      %6.2f ms  (+%.2f ms)\n", pooledMs, pooledMs - raw);
  std::printf("  ... + 1-euro filter             %6.2f ms  (+%.2f ms)\n", euroMs, euroMs - raw);
  std::printf("  paper pooling + 1-euro filter   %6.2f ms  (+%.2f ms)\n", euroPaperMs,
              euroPaperMs - raw);
  // Not timing asserts: these are simulated times, exact for this input.
  // Pooling since the state change must not be slower than the plain mean.
  EXPECT_LE(pooledMs, paperMs + 1e-9);
  // From the filter's definition: the first sample after the step moves the
  // eye 10 deg in 4 ms (2500 deg/s, far over I-VT's 30 deg/s), so it starts
  // a saccade; pooling restarts with it and the 1-euro filter is reset to
  // the new pool's position. The frame that first holds a sample after the
  // step therefore shows the new place, as the newest raw sample does:
  // pooling since the state change and the 1-euro filter add nothing
  // (measured 8.96 ms for all three). That frame comes at most one sample
  // period and one frame after the step: 1000·(1/250 + 1/60) = 20.67 ms.
  EXPECT_NEAR(pooledMs, raw, 1e-9);
  EXPECT_NEAR(euroMs, raw, 1e-9);
  EXPECT_LE(raw, 1000.0 * (1.0 / 250.0 + 1.0 / 60.0));
}

TEST(GazeTracker, CountsSaccadesOfTheSyntheticObserver) {
  double now = 0.0;
  SyntheticObserverSettings settings;
  settings.blinkProbability = 0.0;
  SyntheticObserver truth(display, settings, 0.0);
  int trueSaccades = 0;
  bool inSaccade = false;
  while (truth.nextTimeSec() <= 30.0) {
    const bool s = truth.next().truth == ObserverTruth::saccade;
    trueSaccades += s && !inSaccade;
    inSaccade = s;
  }
  GazeTracker tracker(std::make_unique<SyntheticGazeDevice>(display, settings, [&] { return now; }),
                      display);
  for (int frame = 1; frame <= 30 * 60; ++frame) {
    now = frame / 60.0;
    tracker.update(now);
    expectFinite(tracker.gaze(), "tracker");
  }
  const auto stats = tracker.stats();
  std::printf("30 s: %d true saccades; tracker counted %llu saccades, %llu fixations\n",
              trueSaccades, static_cast<unsigned long long>(stats.filter.saccades),
              static_cast<unsigned long long>(stats.filter.fixations));
  EXPECT_GE(double(stats.filter.saccades), 0.95 * trueSaccades);
  EXPECT_LE(double(stats.filter.saccades), 1.10 * trueSaccades);
}

TEST(FoveaWidening, WidensThenFallsBackWithHysteresis) {
  FoveaWidening widening({2.0, 0.5, 0.1});
  Gaze fixation{{0, 0}, true, GazeState::fixation, 0, 0};
  Gaze saccade{{0, 0}, true, GazeState::saccade, 100, 0};
  EXPECT_EQ(widening.update(fixation, 0.0), (FoveaAdjustment{1.0, false}));
  EXPECT_EQ(widening.update(saccade, 0.1), (FoveaAdjustment{2.0, false}));
  EXPECT_EQ(widening.update(saccade, 0.55), (FoveaAdjustment{2.0, false}));
  EXPECT_EQ(widening.update(saccade, 0.6), (FoveaAdjustment{1.0, true}));   // 0.5 s not fixating
  EXPECT_EQ(widening.update(fixation, 0.7), (FoveaAdjustment{1.0, true}));  // hysteresis
  EXPECT_EQ(widening.update(fixation, 0.75), (FoveaAdjustment{1.0, true}));
  EXPECT_EQ(widening.update(fixation, 0.81), (FoveaAdjustment{1.0, false}));
}

TEST(FoveaWidening, ALostGazeFallsBackInTheSameFrame) {
  FoveaWidening widening({2.0, 0.5, 0.1});
  Gaze fixation{{0, 0}, true, GazeState::fixation, 0, 0};
  Gaze lost{{0, 0}, false, GazeState::lost, 0, 1};
  EXPECT_EQ(widening.update(fixation, 0.0), (FoveaAdjustment{1.0, false}));
  EXPECT_EQ(widening.update(lost, 1.0 / 60.0), (FoveaAdjustment{1.0, true}));
  EXPECT_EQ(widening.update(fixation, 2.0 / 60.0), (FoveaAdjustment{1.0, true}));  // hysteresis
}

TEST(FoveaWidening, CentreFallbackAndAFlakyTrackerDoNotFlip) {
  FoveaWideningSettings settings{2.0, 0.5, 0.1};
  settings.fallback = GazeFallback::centreFoveation;
  settings.centreScale = 4.0;
  FoveaWidening widening(settings);
  Gaze fixation{{0, 0}, true, GazeState::fixation, 0, 0};
  Gaze lost{{0, 0}, false, GazeState::lost, 0, 1};
  EXPECT_EQ(widening.update(lost, 0.0), (FoveaAdjustment{4.0, false, true}));
  EXPECT_EQ(widening.update(lost, 0.5), (FoveaAdjustment{4.0, false, true}));
  // The tracker flickers: fixations of 50 ms between losses never bring the
  // gaze back: the fallback stays.
  for (double t = 0.55; t < 2.0; t += 0.1) {
    EXPECT_EQ(widening.update(fixation, t), (FoveaAdjustment{4.0, false, true})) << t;
    EXPECT_EQ(widening.update(lost, t + 0.05), (FoveaAdjustment{4.0, false, true})) << t;
  }
  EXPECT_EQ(widening.update(fixation, 2.1), (FoveaAdjustment{4.0, false, true}));
  EXPECT_EQ(widening.update(fixation, 2.21), (FoveaAdjustment{1.0, false, false}));
}

}  // namespace
}  // namespace fovea::gaze
