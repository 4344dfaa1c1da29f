#pragma once
// Turns the samples of one frame into the frame's Gaze (paper Sect. 3.3, and
// a little better):
// 1. sanitise: samples with a non-finite time or one earlier than a sample
//    already seen are dropped and counted; valid samples need a finite
//    position within +-1e7 px, else they count as invalid;
// 2. classify every valid sample with I-VT (fixation | saccade);
// 3. temporal pooling: the mean of the frame's valid samples, as in the
//    paper (a 250 Hz tracker gives about 4 per frame at 60 fps). By default
//    only the samples since the last fixation/saccade change are pooled, so
//    a landing saccade is not averaged with its flight;
// 4. optionally the 1-euro filter on fixations; it is reset to the raw
//    position in saccades so it never lags behind them;
// 5. no valid sample: hold the last position for holdInvalidSec (a blink),
//    then the state becomes lost and valid false. Trackers keep sending
//    (invalid) samples through a blink, so no sample at all for
//    maxSilenceSec is a stalled or dead link: lost at once.
#include <cstdint>
#include <optional>
#include <span>

#include "engine/foveation/display_geometry.hpp"
#include "engine/gaze/gaze.hpp"
#include "engine/gaze/ivt_classifier.hpp"
#include "engine/gaze/one_euro_filter.hpp"

namespace fovea::gaze {

struct GazeFilterSettings {
  IvtSettings ivt;
  bool poolSinceStateChange = true;  // false: the paper's plain mean over the frame
  bool oneEuro = false;
  OneEuroSettings oneEuroSettings;
  double holdInvalidSec = 0.25;  // covers a blink (100-300 ms)
  // No sample, valid or not, for this long: the tracker went silent. Above
  // the sample spacing of a 30 Hz tracker and a frame or two of jitter.
  double maxSilenceSec = 0.1;
};

struct GazeFilterCounters {
  std::uint64_t samples = 0;
  std::uint64_t invalidSamples = 0;
  std::uint64_t rejectedSamples = 0;  // non-finite or backwards time
  std::uint64_t fixations = 0;        // fixations begun
  std::uint64_t saccades = 0;         // saccades begun
  std::uint64_t losses = 0;           // times the state became lost
};

class GazeFilter {
 public:
  GazeFilter(const foveation::DisplayGeometry& display, GazeFilterSettings settings = {});
  // `frameTimeSec` is the steady-clock time of the frame (for ageSec).
  Gaze update(std::span<const GazeSample> samples, double frameTimeSec);
  const Gaze& gaze() const { return gaze_; }
  // The source is gone (the device lost its tracker): no blink to hold
  // through, the gaze is lost now. Samples that come later start afresh.
  const Gaze& loseGaze(double frameTimeSec);
  const GazeFilterCounters& counters() const { return counters_; }
  const GazeFilterSettings& settings() const { return settings_; }

 private:
  void enterState(GazeState state);

  foveation::DisplayGeometry display_;
  GazeFilterSettings settings_;
  IvtClassifier ivt_;
  OneEuroFilter oneEuro_;
  double degreesPerPixel_;
  Gaze gaze_;
  GazeFilterCounters counters_;
  GazeState sampleState_ = GazeState::lost;  // of the newest valid sample
  std::optional<double> lastTimeSec_;        // newest accepted sample
  std::optional<double> lastValidTimeSec_;
};

}  // namespace fovea::gaze
