#include "game/tour_report.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "engine/core/median.hpp"
#include "engine/passes/gd_ssao.hpp"

namespace fovea::game {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", value);
  return text;
}

}  // namespace

std::optional<double> aoPassMs(const gpu::FrameTimings& timings) {
  return passes::aoEstimatorMs(timings);
}

std::string tourCsv(const std::vector<TourRow>& rows) {
  std::ostringstream out;
  out << "frame,time_s,mode,gaze_x,gaze_y,gaze_valid,mean_samples,ao_ms,frame_ms,passes\n";
  for (const TourRow& row : rows) {
    out << row.frame << ',' << number(row.timeSec) << ',' << passes::aoModeName(row.mode) << ','
        << number(row.gazePx.x) << ',' << number(row.gazePx.y) << ',' << (row.gazeValid ? 1 : 0)
        << ',' << number(row.meanSamples) << ',';
    if (row.timings) {
      const auto ao = aoPassMs(*row.timings);
      out << (ao ? number(*ao) : "") << ',' << number(row.timings->totalMs()) << ',';
      for (std::size_t i = 0; i < row.timings->passes.size(); ++i)
        out << (i ? ";" : "") << row.timings->passes[i].name << '='
            << number(row.timings->passes[i].milliseconds);
    } else {
      out << ",,";
    }
    out << '\n';
  }
  return out.str();
}

TourSummary summariseTour(const std::vector<TourRow>& rows) {
  std::map<int, const TourRow*> full, gaze;
  double samplesSum = 0.0;
  int gazeRows = 0;
  TourSummary summary;
  for (const TourRow& row : rows) {
    if (row.mode == passes::AoMode::gaze) {
      samplesSum += row.meanSamples;
      ++gazeRows;
    }
    if (row.mode == passes::AoMode::full) summary.samplesFull = row.meanSamples;
    if (!row.timings) continue;
    summary.timingMode = gpu::timingModeName(row.timings->mode);
    (row.mode == passes::AoMode::gaze ? gaze : full)[row.frame] = &row;
  }
  summary.meanSamplesGaze = gazeRows ? samplesSum / gazeRows : 0.0;
  std::vector<double> aoFull, aoGaze, frameFull, frameGaze;
  for (const auto& [frame, g] : gaze) {
    if (frame < kTourWarmupFrames) continue;
    const auto f = full.find(frame);
    if (f == full.end()) continue;
    const auto aoG = aoPassMs(*g->timings), aoF = aoPassMs(*f->second->timings);
    if (!aoG || !aoF) continue;
    aoGaze.push_back(*aoG);
    aoFull.push_back(*aoF);
    frameGaze.push_back(g->timings->totalMs());
    frameFull.push_back(f->second->timings->totalMs());
    if (summary.firstTimedFrame < 0) summary.firstTimedFrame = frame;
    summary.lastTimedFrame = frame;
  }
  summary.timedPairs = static_cast<int>(aoGaze.size());
  summary.aoMsFull = core::median(aoFull);
  summary.aoMsGaze = core::median(aoGaze);
  summary.frameMsFull = core::median(frameFull);
  summary.frameMsGaze = core::median(frameGaze);
  return summary;
}

std::string describeSummary(const TourSummary& s, const std::string& header) {
  // frames.csv numbers the path's frames from 0; the medians are of frames
  // first..last (those with both modes timed) after the warm-up.
  const std::string which =
      s.timedPairs == 0 ? std::string("no frame timed")
      : s.timedPairs == 1
          ? "frame " + std::to_string(s.firstTimedFrame)
          : "median of frames " + std::to_string(s.firstTimedFrame) + "–" +
                std::to_string(s.lastTimedFrame) +
                (s.lastTimedFrame - s.firstTimedFrame + 1 == s.timedPairs
                     ? std::string()
                     : " (" + std::to_string(s.timedPairs) + " of them timed in both modes)");
  char text[1024];
  std::snprintf(text, sizeof text,
                "%s\n"
                "timed frame pairs: %d; times: %s of frames.csv, after %d warm-up frame(s) "
                "not timed (timing mode: %s)\n"
                "AO pass:  full %.3f ms, gaze %.3f ms, ratio gaze/full %.3f\n"
                "frame:    full %.3f ms, gaze %.3f ms, ratio gaze/full %.3f\n"
                "samples per pixel: full %.2f, gaze %.2f (mean)\n",
                header.c_str(), s.timedPairs, which.c_str(), kTourWarmupFrames,
                s.timingMode.empty() ? "-" : s.timingMode.c_str(), s.aoMsFull, s.aoMsGaze,
                s.aoRatio(), s.frameMsFull, s.frameMsGaze, s.frameRatio(), s.samplesFull,
                s.meanSamplesGaze);
  return text;
}

}  // namespace fovea::game
