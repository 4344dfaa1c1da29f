#include "game/flicker_tour.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/file.hpp"
#include "engine/gpu/readback.hpp"
#include "game/flicker_meter.hpp"
#include "game/flicker_report.hpp"
#include "game/screenshot.hpp"
#include "game/tour_stage.hpp"

namespace fovea::game {
namespace {

namespace fs = std::filesystem;

struct FlickerVariant {
  std::string label;  // as the bench names its methods
  passes::GdSsaoSettings ao;
  std::unique_ptr<graph::Executor> executor;
  std::unique_ptr<passes::AoHistory> history;  // its own, with temporal accumulation
  std::vector<std::uint8_t> previous;          // the last displayed frame, RGBA8, top row first
};

// Each variant on `base`, the walk's AO (estimator, radius, intensity);
// the multi-rate mode always with the hemisphere estimator, its only one
// (run the tour with --ao-estimator hemisphere to compare it with GD-SSAO
// as the paper runs it).
std::vector<FlickerVariant> makeVariants(const gpu::ContextInfo& info,
                                         const passes::GdSsaoSettings& base) {
  std::vector<FlickerVariant> variants;
  auto add = [&](std::string label, passes::AoMode mode, double scale) {
    FlickerVariant v;
    v.label = std::move(label);
    v.ao = base;
    v.ao.mode = mode;
    v.ao.foveation.scale = scale;
    v.executor = std::make_unique<graph::Executor>(info);
    variants.push_back(std::move(v));
  };
  // Full-32 first: the meter's viewer adapts to variant 0 (flicker_meter.hpp).
  add("full-32", passes::AoMode::full, 1.0);
  add("gaze-s1", passes::AoMode::gaze, 1.0);
  add("gaze-s1.5", passes::AoMode::gaze, 1.5);
  add("gaze-s2", passes::AoMode::gaze, 2.0);
  add("multirate-s1", passes::AoMode::multirate, 1.0);
  variants.back().ao.estimator = ao::AoEstimator::hemisphere;
  // The multi-rate mode with temporal accumulation (cap Nmax).
  add("multirate-temporal-s1", passes::AoMode::multirate, 1.0);
  variants.back().ao.estimator = ao::AoEstimator::hemisphere;
  variants.back().ao.temporal.enabled = true;
  variants.back().history = std::make_unique<passes::AoHistory>();
  return variants;
}

std::size_t changedPixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) return a.size() / 4;
  std::size_t changed = 0;
  for (std::size_t i = 0; i + 3 < a.size(); i += 4)
    changed += (a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2]) ? 1 : 0;
  return changed;
}

}  // namespace

core::Result<void> runFlickerTour(const WalkOptions& options) {
  auto stage = TourStage::open(options);
  if (!stage) return std::unexpected(stage.error());
  TourStage& tour = **stage;
  std::vector<FlickerVariant> variants = makeVariants(tour.contextInfo(), tour.ao());
  std::vector<std::string> labels;
  for (const auto& v : variants) labels.push_back(v.label);

  const reference::DisplayModel panel;
  FlickerMeter meter(tour.display(), variants.size());
  const auto pixels = static_cast<std::size_t>(options.size.x) * options.size.y;
  FlickerTally tally(labels, pixels * static_cast<std::size_t>(options.frames - 1));
  std::vector<FlickerRow> rows;
  std::string fullChanged;  // the first frame where full-32 was not still
  int written = 0;

  for (int i = 0; i < options.frames; ++i) {
    TourFrame started = tour.startFrame(i);
    const TourFrameTimes& times = started.times;
    const FrameView& view = started.view;
    passes::DeferredFrameSettings& settings = started.settings;
    std::vector<std::vector<float>> luminance;
    std::vector<std::size_t> changed;
    for (FlickerVariant& v : variants) {
      settings.ao = v.ao;
      settings.aoHistory = v.history.get();  // null: the renderer's (not accumulating)
      auto frame = tour.renderer().render(tour.scene(), view, settings, *v.executor);
      if (!frame) return core::fail("frame ", i, " (", v.label, "): ", frame.error().message);
      // Read back at once: the renderer's next frame replaces this one's graph.
      std::vector<std::uint8_t> codes = gpu::readRgba8(*frame->display, gpu::RowOrder::topFirst);
      if (i % options.every == 0 || i == options.frames - 1) {
        char name[64];
        std::snprintf(name, sizeof name, "frame_%04d_%s.png", i, v.label.c_str());
        if (auto saved =
                image::writeImage(options.out / name, {options.size.x, options.size.y, 4, codes});
            !saved)
          return saved;
        ++written;
      }
      changed.push_back(i ? changedPixels(v.previous, codes) : 0);
      luminance.push_back(displayedLuminanceOf(codes, panel));
      v.previous = std::move(codes);
    }
    auto measured = meter.measure(std::move(luminance), settings.gaze.positionPx);
    if (!measured) return core::fail("frame ", i, ": ", measured.error().message);
    for (std::size_t v = 0; v < measured->size(); ++v) {
      const reference::JndStats& s = (*measured)[v].stats;
      const FlickerRow row{.frame = i,
                           .timeSec = times.gazeSec,
                           .variant = variants[v].label,
                           .p99 = s.p99,
                           .max = s.max,
                           .above1 = s.shareAbove1,
                           .pooled = s.pooled,
                           .changedPx = changed[v],
                           .gaze = settings.gaze};
      tally.add(v, row, (*measured)[v].map);
      rows.push_back(row);
    }
    if (!measured->empty() && fullChanged.empty() &&
        (changed[0] != 0 || measured->front().stats.max != 0.0)) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "full-32 changed between frames %d and %d on a still camera: %zu pixels "
                    "differ, JND up to %.4g (expected 0: nothing but the gaze moved)",
                    i - 1, i, changed[0], measured->front().stats.max);
      fullChanged = text;
    }
  }

  const fs::path csv = options.out / "flicker.csv";
  if (auto ok = core::writeFileAtomic(csv, flickerCsv(rows)); !ok) return ok;
  const std::string check = fullChanged.empty()
                                ? "check: full-32 identical in every frame (flicker exactly 0)"
                                : "check FAILED: " + fullChanged;
  const std::string text =
      describeFlicker(tally.summaries(), "fovea-walk headless flicker: " + tour.describe(), check);
  const fs::path summary = options.out / "flicker.txt";
  if (auto ok = core::writeFileAtomic(summary, text); !ok) return ok;
  std::printf("%s", text.c_str());
  std::printf("wrote %d PNG frames, %s and %s\n", written, csv.string().c_str(),
              summary.string().c_str());
  if (!fullChanged.empty()) return core::fail(fullChanged);
  return {};
}

}  // namespace fovea::game
