#pragma once
// One row per (scene, camera, resolution, gaze, method) of `fovea bench`,
// and the files made from them: results.csv, results.json, report.md. Each
// file is rewritten whole and atomically after every configuration, so an
// interrupted run keeps the finished rows.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/image/metrics.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "engine/reference/foveated_metrics.hpp"
#include "engine/reference/jnd.hpp"

namespace fovea::tools {

// Errors of one AO image against one reference.
struct ErrorSet {
  image::ErrorMeasures global;
  // Mean of (method − reference) over the whole image: > 0 is too open.
  double meanBias = 0.0;
  reference::FoveatedErrors foveated;
};

// "full-32" (method "full", n samples), "gaze-s1.5" (method "gaze", scale s,
// Nmax 32) or "gaze-s1-n8" (Nmax 8) for the hemisphere estimator, the
// paper's; the same with a "gtao-" prefix for the horizon-based one
// ("gtao-full-32", "gtao-gaze-s1", "gtao-gaze-s1-n8").
std::string methodLabel(const std::string& method, int samples, double scale,
                        passes::AoEstimator estimator = passes::AoEstimator::hemisphere);

// The references every method is measured against: full-frame 32-sample
// hemisphere SSAO (the paper's), converged 512-sample SSAO, ray-traced AO
// and the screen-space ground truth (reference::heightfieldAo: the depth
// buffer's own surface marched with the ray-traced reference's rays).
inline constexpr std::array<const char*, 4> kReferenceNames{"full32", "ssao512", "raytraced",
                                                            "heightfield"};
inline constexpr std::size_t kSsao512 = 1;      // kReferenceNames' index of the 512-sample SSAO
inline constexpr std::size_t kRaytraced = 2;    // ... of the ray-traced AO
inline constexpr std::size_t kHeightfield = 3;  // ... of the screen-space ground truth

// Peli's eccentricity constant at the ends of the paper's range (Sect. 3.1),
// besides the JND's default (the middle): the band of the model's uncertainty.
inline constexpr std::array<double, 2> kJndKs{0.030, 0.057};

// The perceptual errors of one AO image (as the viewer sees the lit frame,
// reference/jnd.hpp) at one gaze: NaN where they could not be measured.
struct JndColumns {
  // Against each reference (kReferenceNames), the default k. The
  // eccentricity bands are written for the 512-sample SSAO only.
  std::array<reference::JndSummary, kReferenceNames.size()> lit{};
  std::array<reference::JndStats, kJndKs.size()> ssao512ByK{};  // lit, vs the 512-sample SSAO
  reference::JndStats ssao512Ao;  // AO alone as the AO view shows it, vs the 512-sample SSAO
};

struct BenchRow {
  std::string scene;
  int camera = 0;
  int width = 0, height = 0;
  std::string gaze;  // "center", "corner-tl", ...
  double gazeX = 0.0, gazeY = 0.0;
  std::string method;  // "full" or "gaze"
  passes::AoEstimator estimator = passes::AoEstimator::hemisphere;
  int samples = 0;     // full: n; gaze: Nmax
  double scale = 0.0;  // gaze: s
  double meanSamples = 0.0;
  // Medians; the estimator's pass is "ssao" (hemisphere) or "gtao".
  double estimatorMs = 0.0, blurMs = 0.0, aoMs = 0.0, frameMs = 0.0;
  // The same estimator's full-32 time / this one's.
  double aoRatio = 0.0, frameRatio = 0.0;
  // Process CPU time per frame (median) and full-32's / this one's: on a
  // software rasteriser, the work, which the machine's load does not distort.
  double frameCpuMs = 0.0, frameCpuRatio = 0.0;
  int frames = 0;
  // The timed frames' numbers (1 = the method's first warm-up frame): the
  // times above are their medians.
  int firstTimedFrame = 0, lastTimedFrame = 0;
  std::string timedFrames;  // "median of frames 3–7 (after 2 warm-up)"
  std::string timingMode;
  // RMSE against the same estimator's full-32 inside the white spot before
  // the blur (exactly 0: the same samples); after the blur, neighbours from
  // outside leak in. GD-SSAO with Nmax = n < 32 compares with full-n
  // instead, NaN where n is not one of full-frame SSAO's counts.
  double whiteSpotRawRmse = 0.0;
  // The pixels of the white spot that whiteSpotRawRmse and the white-spot
  // errors are taken over (the row's own for GD-SSAO, the paper's s = 1 for
  // the others): 0 would make every white-spot figure vacuously 0.
  std::size_t whiteSpotPixels = 0;
  std::array<ErrorSet, kReferenceNames.size()> errors{};
  JndColumns jnd;

  std::string label() const { return methodLabel(method, samples, scale, estimator); }
};

struct BenchMeta {
  std::string context;     // GL renderer and version
  std::string timingMode;  // fenced or GPU queries
  int frames = 0, warmup = 0, rays = 0;
  std::string command;
  bool complete = true;  // false when interrupted
};

core::Result<void> writeBenchResults(const std::filesystem::path& dir,
                                     const std::vector<BenchRow>& rows, const BenchMeta& meta);

}  // namespace fovea::tools
