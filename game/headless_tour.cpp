#include "game/headless_tour.hpp"

#include <cstdio>
#include <filesystem>

#include "engine/core/file.hpp"
#include "game/flicker_tour.hpp"
#include "game/screenshot.hpp"
#include "game/tour_report.hpp"
#include "game/tour_stage.hpp"

namespace fovea::game {

namespace fs = std::filesystem;

core::Result<void> runHeadlessTour(const WalkOptions& options) {
  if (options.flicker) return runFlickerTour(options);
  auto stage = TourStage::open(options);
  if (!stage) return std::unexpected(stage.error());
  TourStage& tour = **stage;
  // One executor per mode: each keeps its own timer ring, so a frame's times
  // belong to exactly one mode.
  graph::Executor fullExecutor(tour.contextInfo());
  graph::Executor gazeExecutor(tour.contextInfo());

  std::vector<TourRow> rows;
  std::vector<std::size_t> rowOfExecutedFrame[2];  // [mode] executor frame − 1 → row
  auto collectTimings = [&](int slot, graph::Executor& executor) {
    for (auto& timings : executor.timer().takeFinished()) {
      if (timings.passes.empty() || timings.frame == 0) continue;
      const std::size_t index = static_cast<std::size_t>(timings.frame - 1);
      if (index < rowOfExecutedFrame[slot].size())
        rows[rowOfExecutedFrame[slot][index]].timings = std::move(timings);
    }
  };

  int written = 0;
  for (int i = 0; i < options.frames; ++i) {
    TourFrame started = tour.startFrame(i);
    const TourFrameTimes& times = started.times;
    const FrameView& view = started.view;
    passes::DeferredFrameSettings& settings = started.settings;
    const passes::AoMode order[2][2] = {{passes::AoMode::full, passes::AoMode::gaze},
                                        {passes::AoMode::gaze, passes::AoMode::full}};
    for (passes::AoMode mode : order[i % 2]) {
      settings.ao.mode = mode;
      const int slot = mode == passes::AoMode::gaze ? 1 : 0;
      graph::Executor& executor = slot ? gazeExecutor : fullExecutor;
      auto frame = tour.renderer().render(tour.scene(), view, settings, executor);
      if (!frame) return core::fail("frame ", i, ": ", frame.error().message);
      TourRow row{i,
                  times.gazeSec,
                  mode,
                  settings.gaze.positionPx,
                  settings.gaze.valid,
                  meanSamplesPerPixel(*frame, settings.ao, options.size),
                  std::nullopt};
      rowOfExecutedFrame[slot].push_back(rows.size());
      rows.push_back(row);
      collectTimings(slot, executor);
      if (i % options.every == 0 || i == options.frames - 1) {
        char name[64];
        std::snprintf(name, sizeof name, "frame_%04d_%s.png", i, passes::aoModeName(mode));
        if (auto saved = saveDisplay(*frame->display, options.out / name); !saved) return saved;
        ++written;
      }
    }
  }

  // GPU queries: the last frames' results are still in flight.
  fullExecutor.timer().finish();
  collectTimings(0, fullExecutor);
  gazeExecutor.timer().finish();
  collectTimings(1, gazeExecutor);

  const fs::path csv = options.out / "frames.csv";
  if (auto ok = core::writeFileAtomic(csv, tourCsv(rows)); !ok) return ok;
  const TourSummary summary = summariseTour(rows);
  const std::string text = describeSummary(summary, "fovea-walk headless tour: " + tour.describe());
  const fs::path summaryFile = options.out / "summary.txt";
  if (auto ok = core::writeFileAtomic(summaryFile, text); !ok) return ok;
  std::printf("%s", text.c_str());
  std::printf("wrote %d PNG frames, %s and %s\n", written, csv.string().c_str(),
              summaryFile.string().c_str());
  return {};
}

}  // namespace fovea::game
