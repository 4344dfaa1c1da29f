#pragma once
// The flicker measurement's record (flicker_tour.hpp): one row per frame
// t ≥ 1 and variant with the JND of frame t against frame t − 1, the CSV,
// and per variant the figures over the run.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "engine/foveation/fovea_gaze.hpp"
#include "game/pooled_percentile.hpp"

namespace fovea::game {

struct FlickerRow {
  int frame = 0;
  double timeSec = 0.0;  // gaze time
  std::string variant;   // "full-32", "gaze-s1", …
  // The frame's JND map against the frame before (reference::JndStats).
  double p99 = 0.0, max = 0.0;
  double above1 = 0.0;          // share of pixels with JND > 1
  double pooled = 0.0;          // Minkowski-pooled over the frame's pixels (β = 4)
  std::size_t changedPx = 0;    // pixels whose displayed code changed
  foveation::FoveaGaze gaze{};  // the frame's gaze (the viewer's), as the tracker gave it
};

// frame,time_s,variant,p99,max,above1,pooled,changed_px,gaze_x,gaze_y,gaze_valid,s_multiplier,full_quality
std::string flickerCsv(const std::vector<FlickerRow>& rows);

struct VariantFlicker {
  std::string variant;
  int frames = 0;               // frames measured (t ≥ 1)
  double meanP99 = 0.0;         // mean over frames of the frame's p99
  double maxP99 = 0.0;          // max over frames of the frame's p99
  double shareP99Above1 = 0.0;  // share of frames whose p99 > 1
  double pooledP99 = 0.0;       // nearest-rank p99 of every pixel of every frame's map together
  double max = 0.0;             // the largest JND of the run
};

// Gathers the rows and maps of a run; each variant's maps must add up to
// pixelsPerVariant values (frames × pixels) before summaries().
class FlickerTally {
 public:
  FlickerTally(std::vector<std::string> variants, std::size_t pixelsPerVariant);
  void add(std::size_t variant, const FlickerRow& row, std::span<const float> map);
  std::vector<VariantFlicker> summaries() const;

 private:
  std::vector<VariantFlicker> sums_;
  std::vector<PooledPercentile> pooled_;
};

// The summary text: the header, one line per variant, and `check` (what the
// run verified, e.g. that full-32 did not change).
std::string describeFlicker(const std::vector<VariantFlicker>& variants, const std::string& header,
                            const std::string& check);

}  // namespace fovea::game
