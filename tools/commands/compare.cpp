// `fovea compare TEST REF --gaze X,Y [--display paper|W_CM,H_CM,D_CM] [--peak CD]
//  [--contrast R] [--map F.png] [--json]`: how visible TEST's difference
// from REF is to a viewer looking at the gaze (docs/metrics.md): the JOD
// score, then the masked and the strict JND (p99, share above 1, pooled),
// over the frame and per eccentricity band. The images are display-encoded
// (8-bit PNG, or float EXR/PNG read as display values in [0, 1]) and shown on
// a panel of --peak cd/m² and --contrast : 1 (sRGB curve,
// displayed_luminance.hpp). --map writes the masked JND map as a heat map
// (black 0, red 1 JND, yellow 2, white ≥ 3), whole or not at all.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/foveation/display_geometry.hpp"
#include "engine/image/image_file.hpp"
#include "engine/reference/displayed_luminance.hpp"
#include "engine/reference/image_comparison.hpp"
#include "engine/reference/lighting.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using namespace fovea;

struct Options {
  std::string test, reference;
  std::optional<glm::dvec2> gaze;
  std::string display = "paper";
  double peakCdM2 = 200.0;
  double contrast = 1000.0;
  std::optional<std::string> map;
  bool json = false;
  bool bandStats = false;                 // hidden: per-band pools for tools/fit_jod.py
  std::vector<std::string> also;          // hidden: more test images for --band-stats
  double k = reference::JndSettings{}.k;  // hidden: Peli's k, for the fit's grid
};

struct Luminance {
  int width = 0, height = 0;
  std::vector<float> values;
};

double srgbToLinear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// The image as the panel shows it, in cd/m²: 8-bit codes through the
// bench's own display model, float values (EXR) through the same curve.
core::Result<Luminance> displayed(const std::string& path, const char* what,
                                  const reference::DisplayModel& model) {
  const bool isFloat = std::filesystem::path(path).extension() == ".exr";
  Luminance out;
  if (!isFloat) {
    auto image = image::readImage8(path);
    if (!image) return core::fail("the ", what, " image ", image.error().message);
    out.width = image->width;
    out.height = image->height;
    const int c = image->channels;
    out.values.resize(static_cast<std::size_t>(out.width) * out.height);
    for (std::size_t i = 0; i < out.values.size(); ++i) {
      const std::uint8_t* p = &image->pixels[i * static_cast<std::size_t>(c)];
      const glm::u8vec3 code = c >= 3 ? glm::u8vec3(p[0], p[1], p[2]) : glm::u8vec3(p[0]);
      out.values[i] = static_cast<float>(reference::displayedLuminance(code, model));
    }
    return out;
  }
  auto image = image::readImageFloat(path);
  if (!image) return core::fail("the ", what, " image ", image.error().message);
  out.width = image->width;
  out.height = image->height;
  const int c = image->channels;
  out.values.resize(static_cast<std::size_t>(out.width) * out.height);
  for (std::size_t i = 0; i < out.values.size(); ++i) {
    const float* p = &image->pixels[i * static_cast<std::size_t>(c)];
    glm::dvec3 rgb = c >= 3 ? glm::dvec3(p[0], p[1], p[2]) : glm::dvec3(p[0]);
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(rgb[k]))
        return core::fail(path, ": pixel (", i % static_cast<std::size_t>(out.width), ", ",
                          i / static_cast<std::size_t>(out.width), ") channel ", k, " is ", rgb[k],
                          " (expected a display value in [0, 1])");
    rgb = glm::clamp(rgb, 0.0, 1.0);
    const double y =
        0.2126 * srgbToLinear(rgb.x) + 0.7152 * srgbToLinear(rgb.y) + 0.0722 * srgbToLinear(rgb.z);
    out.values[i] = static_cast<float>(model.blackCdM2 + (model.peakCdM2 - model.blackCdM2) * y);
  }
  return out;
}

core::Result<void> writeHeatMap(const std::string& path, const std::vector<float>& jnd, int width,
                                int height) {
  image::Image8 heat{width, height, 3, std::vector<std::uint8_t>(jnd.size() * 3)};
  for (std::size_t i = 0; i < jnd.size(); ++i) {
    const double t = std::clamp(static_cast<double>(jnd[i]) / 3.0, 0.0, 1.0);
    for (int k = 0; k < 3; ++k)  // "hot": red rises over [0, 1] JND, green [1, 2], blue [2, 3]
      heat.pixels[i * 3 + static_cast<std::size_t>(k)] =
          static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(3.0 * t - k, 0.0, 1.0)));
  }
  return image::writeImage(path, heat);
}

void printStats(const char* label, const reference::JndStats& s) {
  std::printf("  %-10s p99 %8.4f  above-1 %7.4f  pooled %8.4f  (%zu px)\n", label, s.p99,
              s.shareAbove1, s.pooled, s.pixels);
}

const char* const kBandNames[] = {"0-2 deg", "2-5 deg", "5-10 deg", "10-20 deg", "> 20 deg"};

void printText(const reference::Comparison& c) {
  std::printf("JOD %.4f\n", c.jod);
  for (const auto& [name, summary] :
       {std::pair{"masked JND", &c.masked}, {"strict JND", &c.strict}}) {
    std::printf("%s\n", name);
    printStats("all", summary->all);
    for (std::size_t b = 0; b < reference::kJndEccentricityBands; ++b)
      if (summary->byEccentricity[b].pixels > 0)
        printStats(kBandNames[b], summary->byEccentricity[b]);
  }
}

void printJsonStats(const char* prefix, const reference::JndSummary& s) {
  std::printf(", \"%s_p99\": %.6g, \"%s_above1\": %.6g, \"%s_pooled\": %.6g", prefix, s.all.p99,
              prefix, s.all.shareAbove1, prefix, s.all.pooled);
  std::printf(", \"%s_bands\": [", prefix);
  for (std::size_t b = 0; b < reference::kJndEccentricityBands; ++b) {
    const auto& e = s.byEccentricity[b];
    std::printf(
        "%s{\"from_deg\": %g, \"pixels\": %zu, \"p99\": %.6g, \"above1\": %.6g, "
        "\"pooled\": %.6g}",
        b ? ", " : "", reference::kBandEdgesDeg[b], e.pixels, e.p99, e.shareAbove1, e.pooled);
  }
  std::printf("]");
}

core::Result<Luminance> sameSize(core::Result<Luminance> test, const std::string& path,
                                 const Luminance& ref, const std::string& refPath) {
  if (test && (test->width != ref.width || test->height != ref.height))
    return core::fail("the test image ", path, " is ", test->width, "x", test->height,
                      " but the reference ", refPath, " is ", ref.width, "x", ref.height,
                      " (expected the same size)");
  return test;
}

// --band-stats: one CSV row per test image (TEST, then every --also): the
// image, each band's centre frequency in cpd at the display's centre, then
// the per-band pools Q_b at several spatial exponents β (tools/fit_jod.py
// fits the JOD mapping on them). One reference and viewer serve them all.
core::Result<void> printBandStats(const Options& o, const reference::ImageComparer& comparer,
                                  const Luminance& ref, const reference::DisplayModel& model,
                                  const foveation::DisplayGeometry& display,
                                  const reference::ComparisonSettings& settings) {
  std::vector<std::string> tests{o.test};
  tests.insert(tests.end(), o.also.begin(), o.also.end());
  for (const auto& path : tests) {
    auto test = sameSize(displayed(path, "test", model), path, ref, o.reference);
    if (!test) return std::unexpected(test.error());
    auto c = comparer.compare({test->width, test->height, test->values});
    if (!c) return std::unexpected(c.error());
    std::printf("%s", path.c_str());
    for (const double cpd : reference::bandCentreCpd(display)) std::printf(",%.9g", cpd);
    for (const double beta : {0.5, 0.75, 1.0, reference::JodSettings{}.spatialBeta, 2.0, 3.0, 4.0})
      for (const double q : reference::pooledBandDifferences(c->maskedBands, settings.jod.p, beta))
        std::printf(",%.9g", q);
    std::printf("\n");
    std::fflush(stdout);
  }
  return {};
}

core::Result<void> run(const Options& o) {
  const reference::DisplayModel model{o.peakCdM2, o.peakCdM2 / o.contrast};
  auto first = displayed(o.test, "test", model);  // in the order given
  if (!first) return std::unexpected(first.error());
  auto ref = displayed(o.reference, "reference", model);
  if (!ref) return std::unexpected(ref.error());
  auto test = sameSize(std::move(first), o.test, *ref, o.reference);
  if (!test) return std::unexpected(test.error());
  auto display = foveation::DisplayGeometry::parse(o.display, {test->width, test->height});
  if (!display) return std::unexpected(display.error());
  const glm::dvec2 gaze = *o.gaze;
  if (gaze.x < 0.0 || gaze.y < 0.0 || gaze.x > test->width || gaze.y > test->height)
    return core::fail("--gaze ", gaze.x, ",", gaze.y, " lies off the ", test->width, "x",
                      test->height, " image (expected 0 <= X <= ", test->width,
                      " and 0 <= Y <= ", test->height, ", render pixels from the top left)");
  reference::ComparisonSettings settings;
  settings.jnd.k = o.k;
  auto comparer = reference::ImageComparer::make({ref->width, ref->height, ref->values}, *display,
                                                 gaze, settings);
  if (!comparer) return std::unexpected(comparer.error());
  if (o.bandStats) return printBandStats(o, *comparer, *ref, model, *display, settings);
  auto c = comparer->compare({test->width, test->height, test->values});
  if (!c) return std::unexpected(c.error());
  if (o.map)
    if (auto written = writeHeatMap(*o.map, c->maskedMap, test->width, test->height); !written)
      return written;
  if (o.json) {
    std::printf("{\"jod\": %.6f", c->jod);
    printJsonStats("masked", c->masked);
    printJsonStats("strict", c->strict);
    std::printf("}\n");
  } else {
    printText(*c);
  }
  return {};
}

cli::Run declareCompare(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("test", o->test, "the test image (display-encoded PNG, or EXR)")->required();
  app.add_option("reference", o->reference, "the reference image, the same size")->required();
  cli::addRead(
      app, "--gaze", o->gaze,
      [](std::string_view text) {
        return cli::parsePoint(text, "in image pixels (origin top-left)");
      },
      "where the viewer looks, in image pixels from the top left", "X,Y")
      ->required();
  app.add_option("--display", o->display, "the display: paper, or its size and distance in cm")
      ->type_name("paper|W_CM,H_CM,D_CM")
      ->default_str("paper");
  cli::addPositiveNumber(app, "--peak", o->peakCdM2, 1e5, "the panel's peak luminance", "CD");
  cli::addNumber(app, "--contrast", o->contrast, 1.0, 1e7, "the panel's contrast ratio", "R");
  app.add_option("--map", o->map, "writes the masked JND heat map")->type_name("F.png");
  app.add_flag("--json", o->json, "prints one JSON object");
  app.add_flag("--band-stats", o->bandStats, "per-band pools for tools/fit_jod.py")->group("");
  app.add_option("--also", o->also, "more test images, the same reference")->group("");
  cli::addNumber(app, "--jnd-k", o->k, 0.0, 1.0, "Peli's eccentricity constant k")->group("");
  return [o](const std::string&) {
    if (auto done = run(*o); !done) return cli::reportError("compare", done.error());
    return 0;
  };
}

const cli::Registration registration{
    "compare", "JOD, masked and strict JND of a test image against a reference", declareCompare};

}  // namespace
