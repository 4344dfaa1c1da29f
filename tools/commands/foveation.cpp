// `fovea foveation [--display paper|W_CM,H_CM,D_CM] [--gaze X,Y] [--scale S]
//  [--nmin N] [--nmax N] [--native]`: the paper's numbers from the model —
// the white-spot radius, the eccentricity of the screen corners and the mean
// samples per pixel for the gaze at the centre and at each corner, at
// 1280x720, 1920x1080 and 3840x2160 on the same physical display.
// --gaze X,Y (in 1920x1080 display pixels, like the paper's Fig. 4) adds a row.
// Each size also prints the ideal work ratio of multi-rate AO (issue 16,
// engine/foveation/ao_rate_tiles.hpp) beside the paper's.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "engine/foveation/ao_rate_tiles.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/foveation/gd_csf.hpp"
#include "engine/foveation/sample_budget.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using namespace fovea;
using foveation::DisplayGeometry;

double meanSamples(const DisplayGeometry& display, glm::dvec2 gazePx,
                   const foveation::FoveationSettings& settings) {
  return foveation::meanSampleCount(foveation::makeSampleBudget(display, gazePx, settings),
                                    display.renderPx.x, display.renderPx.y);
}

// Pixels from the screen centre to where E reaches `radiusDeg`, horizontally.
double radiusPx(const DisplayGeometry& display, double radiusDeg) {
  const glm::dvec2 centre = display.centrePx();
  double lo = 0.0, hi = 1e6;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (display.eccentricityDeg(centre + glm::dvec2(mid, 0.0), centre) < radiusDeg ? lo : hi) = mid;
  }
  return lo;
}

struct Options {
  foveation::FoveationSettings settings;
  bool native = false;
  std::optional<std::string> display;  // absent: the paper's, at a 1920x1080 native size
  std::optional<glm::dvec2> gaze;      // in 1920x1080 display pixels
};

core::Result<void> run(Options& o) {
  foveation::FoveationSettings& settings = o.settings;
  if (auto valid = settings.validate("--nmin/--nmax/--scale"); !valid) return valid;
  settings.limitGrid = o.native ? foveation::PixelGrid::native : foveation::PixelGrid::render;
  auto base = DisplayGeometry::parse(o.display.value_or("paper"), {1920, 1080});
  if (!base) return std::unexpected(base.error());

  std::printf(
      "display %.1f x %.2f cm at %.0f cm, native %dx%d; N %d..%d, s %.2f; f_d on the %s "
      "grid at the screen centre\n",
      base->widthCm, base->heightCm, base->viewingDistanceCm, base->nativePx.x, base->nativePx.y,
      settings.minSamples, settings.maxSamples, settings.scale, o.native ? "native" : "render");
  std::printf("%-10s %8s %10s %10s %8s %8s %8s %8s %8s %8s\n", "render", "f_d cpd", "white deg",
              "white px", "corner E", "centre", "TL", "TR", "BL", "BR");
  for (const glm::ivec2 size :
       {glm::ivec2(1280, 720), glm::ivec2(1920, 1080), glm::ivec2(3840, 2160)}) {
    DisplayGeometry display = base->withRenderSize(size);
    if (!o.display) display.nativePx = {1920, 1080};
    const double fd = foveation::displayLimitCpd(display, settings.limitGrid);
    const double whiteDeg =
        std::max(0.0, foveation::kFovealCutoffCpd * foveation::kHalfCutoffEccentricityDeg *
                              settings.scale / fd -
                          foveation::kHalfCutoffEccentricityDeg);
    const glm::dvec2 s(size);
    const double cornerDeg = display.eccentricityDeg({0.0, 0.0}, display.centrePx());
    std::printf("%4dx%-5d %8.2f %10.2f %10.1f %8.2f", size.x, size.y, fd, whiteDeg,
                radiusPx(display, whiteDeg), cornerDeg);
    for (const glm::dvec2 gaze :
         {s * 0.5, glm::dvec2(0, 0), glm::dvec2(s.x, 0), glm::dvec2(0, s.y), s})
      std::printf(" %8.2f", meanSamples(display, gaze, settings));
    // The spatial work of multi-rate AO (issue 16): N(E) per pixel over the
    // square of its tile's rate, beside the paper's N(E), both against Nmax.
    const foveation::AoRateWork work =
        foveation::aoRateWork(foveation::makeSampleBudget(display, s * 0.5, settings),
                              foveation::classifyAoRateTiles(display, s * 0.5, settings.scale));
    std::printf("   ideal %.2fx at the centre, multi-rate %.2fx\n",
                work.fullSamples / work.paperSamples, work.fullSamples / work.multiRateSamples);
    if (o.gaze) {
      const glm::dvec2 gaze = *o.gaze * s / glm::dvec2(1920.0, 1080.0);
      std::printf("%10s gaze (%.0f, %.0f): mean %.2f samples per pixel\n", "", gaze.x, gaze.y,
                  meanSamples(display, gaze, settings));
    }
  }
  std::printf("columns: mean samples per pixel with the gaze at the centre and at each corner\n");
  std::printf(
      "ideal: Nmax over the mean N(E) (the paper); multi-rate: Nmax over the mean N(E)/rate^2, "
      "rate 1, 2, 4 per %dx%d tile from s*fc(E) against f_d/2, f_d/4 (spatial work alone)\n",
      foveation::kAoRateTileSizePx, foveation::kAoRateTileSizePx);
  return {};
}

cli::Run declareFoveation(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--display", o->display, "the display: paper, or its size and distance in cm")
      ->type_name("paper|W_CM,H_CM,D_CM");
  cli::addRead(
      app, "--gaze", o->gaze,
      [](std::string_view text) { return cli::parsePoint(text, "in 1920x1080 display pixels"); },
      "adds a row for this gaze, in 1920x1080 display pixels", "X,Y");
  cli::addNumber(app, "--scale", o->settings.scale, -std::numeric_limits<double>::infinity(),
                 std::numeric_limits<double>::infinity(), "s, the fovea's widening (>= 1)", "S");
  cli::addWholeNumber(app, "--nmin", o->settings.minSamples, 1, 64, "fewest samples per pixel");
  cli::addWholeNumber(app, "--nmax", o->settings.maxSamples, 1, 64, "most samples per pixel");
  app.add_flag("--native", o->native, "f_d on the display's native pixel grid, not the render's");
  return [o](const std::string&) {
    if (auto done = run(*o); !done) return cli::reportError("foveation", done.error());
    return 0;
  };
}

const cli::Registration registration{
    "foveation",
    "the model's numbers: white spot, corner eccentricity, mean samples per pixel at 720p, "
    "1080p, 4K",
    declareFoveation};

}  // namespace
