#include "game/headless_tour.hpp"

#include <cstdio>
#include <filesystem>

#include "engine/core/file.hpp"
#include "game/contact_sheet.hpp"
#include "game/flicker_tour.hpp"
#include "game/screenshot.hpp"
#include "game/tour_report.hpp"
#include "game/tour_stage.hpp"

namespace fovea::game {

namespace fs = std::filesystem;

// The sheet's tiles are at most this wide, so three columns fit on a screen.
constexpr int kSheetTileMaxWidth = 640;
constexpr int kSheetGapPx = 8;

// The contact sheet's gaze and ROI tiles of one frame: gaze-dependent AO and
// the ROI mask, each with the gaze marked. Rendered on their own executor,
// outside the timed pair, so the marker costs the timings nothing.
core::Result<void> addMarkedTiles(TourStage& tour, TourFrame& frame, graph::Executor& executor,
                                  int shrink, std::vector<image::Image8>& row) {
  FrameView marked = frame.view;
  marked.showGaze = true;
  frame.settings.ao.mode = passes::AoMode::gaze;
  for (WalkView view : {WalkView::final, WalkView::roi}) {
    marked.view = view;
    auto rendered = tour.renderer().render(tour.scene(), marked, frame.settings, executor);
    if (!rendered)
      return core::fail("contact sheet, ", walkViewName(view), " view: ", rendered.error().message);
    row.push_back(shrinkByBoxAverage(readDisplay(*rendered->display), shrink));
  }
  return {};
}

core::Result<void> runHeadlessTour(const WalkOptions& options) {
  if (options.flicker) return runFlickerTour(options);
  auto stage = TourStage::open(options);
  if (!stage) return std::unexpected(stage.error());
  TourStage& tour = **stage;
  // One executor per mode: each keeps its own timer ring, so a frame's times
  // belong to exactly one mode.
  graph::Executor fullExecutor(tour.contextInfo());
  graph::Executor gazeExecutor(tour.contextInfo());
  graph::Executor sheetExecutor(tour.contextInfo());
  const int shrink = contactSheetShrink(options.size.x, kSheetTileMaxWidth);
  std::vector<std::vector<image::Image8>> sheetRows;
  std::string sheetFrames;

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
    const bool sampled = i % options.every == 0 || i == options.frames - 1;
    std::vector<image::Image8> sheetRow;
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
      if (sampled) {
        char name[64];
        std::snprintf(name, sizeof name, "frame_%04d_%s.png", i, passes::aoModeName(mode));
        image::Image8 shown = readDisplay(*frame->display);
        if (auto saved = image::writeImage(options.out / name, shown); !saved) return saved;
        if (mode == passes::AoMode::full) sheetRow.push_back(shrinkByBoxAverage(shown, shrink));
        ++written;
      }
    }
    if (sampled) {
      if (auto added = addMarkedTiles(tour, started, sheetExecutor, shrink, sheetRow); !added)
        return core::fail("frame ", i, ": ", added.error().message);
      sheetRows.push_back(std::move(sheetRow));
      sheetFrames += (sheetFrames.empty() ? "" : ", ") + std::to_string(i);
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

  auto sheet = composeContactSheet(sheetRows, kSheetGapPx);
  if (!sheet) return std::unexpected(sheet.error());
  const fs::path sheetFile = options.out / "contact_sheet.png";
  if (auto ok = image::writeImage(sheetFile, *sheet); !ok) return ok;
  std::printf(
      "contact sheet: %s (%dx%d; rows: frames %s; columns: full AO | gaze-dependent AO, "
      "gaze marked | ROI mask, gaze marked)\n",
      sheetFile.string().c_str(), sheet->width, sheet->height, sheetFrames.c_str());
  return {};
}

}  // namespace fovea::game
