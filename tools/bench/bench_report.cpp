#include "tools/bench/bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/core/median.hpp"
#include "engine/core/parallel.hpp"
#include "engine/foveation/sample_budget.hpp"
#include "engine/reference/foveated_metrics.hpp"
#include "tools/bench/bench_images.hpp"

namespace fovea::tools::bench {
namespace {

// The white spot (1 where N(E) = Nmax) and N(E)/Nmax of a GD-SSAO variant.
std::pair<std::vector<float>, std::vector<float>> whiteSpot(const Variant& v, glm::ivec2 size) {
  const auto counts = foveation::sampleCountMap(v.budget, size.x, size.y);
  std::vector<float> mask(counts.size()), level(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    mask[i] = counts[i] >= v.budget.maxSamples ? 1.0f : 0.0f;
    level[i] = static_cast<float>(counts[i]) / static_cast<float>(v.budget.maxSamples);
  }
  return {mask, level};
}

// Mean of (a − b) over all pixels: the bias of a against b.
double meanBias(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.empty() || a.size() != b.size()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sum += static_cast<double>(a[i]) - static_cast<double>(b[i]);
  return sum / static_cast<double>(a.size());
}

}  // namespace

void fullFrameErrors(std::vector<Variant>& variants, const References& refs, glm::ivec2 size) {
  std::vector<std::pair<Variant*, std::size_t>> pairs;
  for (auto& v : variants)
    if (v.gaze < 0)
      for (std::size_t r = 0; r < refs.size(); ++r) pairs.emplace_back(&v, r);
  core::parallelFor(pairs.size(), core::hardwareThreads(), [&](std::size_t i) {
    auto [v, r] = pairs[i];
    if (auto e = image::compare({size.x, size.y, v->ao}, {size.x, size.y, *refs[r]}))
      v->global[r] = *e;
    v->bias[r] = meanBias(v->ao, *refs[r]);
  });
}

void Report::appendRows(const std::string& sceneName, std::size_t cameraIndex, glm::ivec2 size,
                        const std::string& viewTag, const foveation::DisplayGeometry& display,
                        const BenchGaze& gaze, int gazeIndex, const std::vector<Variant>& variants,
                        const References& refs) {
  const std::string tag = viewTag + "_" + gaze.name;
  std::vector<const Variant*> methods;
  // The white spot of gaze-s1 depends on the foveation only: the paper's
  // variant where it was run, else the other estimator's.
  const Variant* paper = nullptr;
  for (const auto& v : variants) {
    if (v.gaze >= 0 && v.gaze != gazeIndex) continue;
    methods.push_back(&v);
    if (v.isGazeS1() && (!paper || v.isPaperGaze())) paper = &v;
    if (v.gaze >= 0)
      (void)writeGray(o_.out / "images" / (tag + "_" + v.label() + ".png"), v.ao, size);
  }
  const auto [paperMask, paperLevels] = whiteSpot(*paper, size);
  (void)writeGray(o_.out / "images" / (tag + "_roi.png"), paperLevels, size);

  // Each image low-passed once (the filter is linear): references first.
  const reference::FoveationField field(display, gaze.px);
  std::vector<const std::vector<float>*> images(refs.begin(), refs.end());
  for (const Variant* v : methods) images.push_back(&v->ao);
  std::vector<std::vector<double>> lowPassed(images.size());
  core::parallelFor(images.size(), core::hardwareThreads(), [&](std::size_t i) {
    lowPassed[i] = field.lowPass(image::GrayView{size.x, size.y, *images[i]});
  });

  std::vector<BenchRow> rows(methods.size());
  core::parallelFor(methods.size(), core::hardwareThreads(), [&](std::size_t m) {
    const Variant& v = *methods[m];
    // Times and raw errors are against the same estimator's full budget.
    const Variant* full32 = findFull(variants, v.estimator, kReferenceSamples);
    const double fullAo = core::median(full32->aoChainMs);
    const double fullFrame = core::median(full32->frameMs);
    const double fullCpu = core::median(full32->frameCpuMs);
    BenchRow& row = rows[m];
    row.scene = sceneName;
    row.camera = static_cast<int>(cameraIndex);
    row.width = size.x;
    row.height = size.y;
    row.gaze = gaze.name;
    row.gazeX = gaze.px.x;
    row.gazeY = gaze.px.y;
    row.method = v.method;
    row.estimator = v.estimator;
    row.samples = v.samples;
    row.scale = v.scale;
    std::vector<float> mask = paperMask;
    if (v.gaze >= 0) {
      const auto [ownMask, levels] = whiteSpot(v, size);
      mask = ownMask;
      double sum = 0.0;
      for (float l : levels) sum += l * v.budget.maxSamples;
      row.meanSamples = sum / static_cast<double>(levels.size());
    } else {
      row.meanSamples = v.samples;
    }
    row.whiteSpotPixels = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1.0f));
    row.estimatorMs = core::median(v.estimatorMs);
    row.aoMs = core::median(v.aoChainMs);
    row.blurMs = core::median(v.blurMs);
    row.frameMs = core::median(v.frameMs);
    row.aoRatio = row.aoMs > 0.0 ? fullAo / row.aoMs : 0.0;
    row.frameRatio = row.frameMs > 0.0 ? fullFrame / row.frameMs : 0.0;
    row.frameCpuMs = core::median(v.frameCpuMs);
    row.frameCpuRatio = row.frameCpuMs > 0.0 ? fullCpu / row.frameCpuMs : 0.0;
    row.frames = static_cast<int>(v.frameMs.size());
    const auto timedFrames = v.timedFrames();
    if (!timedFrames.empty()) {
      row.firstTimedFrame = static_cast<int>(timedFrames.front());
      row.lastTimedFrame = static_cast<int>(timedFrames.back());
    }
    row.timedFrames =
        gpu::describeTimedFrames(timedFrames, static_cast<std::uint64_t>(meta_.warmup));
    row.timingMode = meta_.timingMode;
    // Inside its white spot GD-SSAO with Nmax = n takes full-n's samples.
    const Variant* sameSamples = v.gaze < 0 ? full32 : findFull(variants, v.estimator, v.samples);
    row.whiteSpotRawRmse =
        sameSamples && !v.aoRaw.empty()
            ? image::rmse({size.x, size.y, v.aoRaw}, {size.x, size.y, sameSamples->aoRaw}, mask)
            : std::numeric_limits<double>::quiet_NaN();
    if (const auto slot = static_cast<std::size_t>(v.gaze < 0 ? gazeIndex : 0); slot < v.jnd.size())
      row.jnd = v.jnd[slot];
    const image::GrayView mine{size.x, size.y, v.ao};
    for (std::size_t r = 0; r < refs.size(); ++r) {
      const image::GrayView ref{size.x, size.y, *refs[r]};
      if (v.gaze < 0) {
        row.errors[r].global = v.global[r];
        row.errors[r].meanBias = v.bias[r];
      } else {
        if (auto global = image::compare(mine, ref)) row.errors[r].global = *global;
        row.errors[r].meanBias = meanBias(v.ao, *refs[r]);
      }
      if (auto fov = reference::foveatedErrors(mine, ref, lowPassed[refs.size() + m], lowPassed[r],
                                               field, mask))
        row.errors[r].foveated = *fov;
    }
  });
  const auto find = [&](const std::string& label) {
    return std::find_if(rows.begin(), rows.end(),
                        [&](const BenchRow& r) { return r.label() == label; });
  };
  bool first = true;
  for (passes::AoEstimator estimator : o_.estimators) {
    const auto p = find(methodLabel("gaze", kReferenceSamples, 1.0, estimator));
    const auto f = find(methodLabel("full", kReferenceSamples, 0.0, estimator));
    if (p == rows.end() || f == rows.end()) continue;
    if (first)
      std::printf("  %s: times are the %s, timing mode: %s\n", gaze.name.c_str(),
                  f->timedFrames.c_str(), meta_.timingMode.c_str());
    first = false;
    const bool hemisphere = estimator == passes::AoEstimator::hemisphere;
    std::printf(
        "  %s: %s AO %.2f ms, frame %.2f ms; %s: mean N %.2f, AO ratio %.2f, frame ratio %.2f, "
        "frame CPU ratio %.2f; RMSE vs full-32 %.4f (white spot %.2g, raw %.2g), vs ray-traced "
        "%.4f (%s: %.4f); JND p99 vs SSAO-512 %.3g (%s: %.3g)\n",
        gaze.name.c_str(), f->label().c_str(), f->aoMs, f->frameMs,
        hemisphere ? "GD-SSAO s=1" : p->label().c_str(), p->meanSamples, p->aoRatio, p->frameRatio,
        p->frameCpuRatio, p->errors[0].global.rmse, p->errors[0].foveated.whiteSpotRmse,
        p->whiteSpotRawRmse, p->errors[kRaytraced].global.rmse, f->label().c_str(),
        f->errors[kRaytraced].global.rmse, p->jnd.lit[kSsao512].all.p99, f->label().c_str(),
        f->jnd.lit[kSsao512].all.p99);
    std::printf(
        "  %s: %s vs ray-traced RMSE %.4f bias %+.4f, vs screen-space GT RMSE %.4f "
        "bias %+.4f\n",
        gaze.name.c_str(), f->label().c_str(), f->errors[kRaytraced].global.rmse,
        f->errors[kRaytraced].meanBias, f->errors[kHeightfield].global.rmse,
        f->errors[kHeightfield].meanBias);
  }
  for (auto& row : rows) rows_.push_back(std::move(row));
}

}  // namespace fovea::tools::bench
