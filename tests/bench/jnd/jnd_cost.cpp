// jnd_cost: what the JND metric costs per step at the bench's sizes, on all
// cores (median of --repeats runs). Not a ctest test (timings are never
// asserted); the smoke run below only checks it runs. The images are noise
// on a mid-grey: the cost does not depend on content.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "engine/reference/jnd.hpp"

namespace {

using namespace fovea;

template <typename F>
double medianMs(int repeats, const F& f) {
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

bool measure(glm::ivec2 size, int repeats) {
  const auto n = static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> noise(-1.0f, 1.0f);
  std::vector<float> test(n), reference(n, 50.0f);
  for (auto& v : test) v = 50.0f + noise(rng);
  const auto display = foveation::DisplayGeometry::paper().withRenderSize(size);
  const image::GrayView testView{size.x, size.y, test}, refView{size.x, size.y, reference};
  auto ref = reference::JndReference::make(refView);  // also builds the size's band plan
  auto spectrum = reference::JndSpectrum::make(testView);
  auto viewer = reference::JndViewer::make(display, display.centrePx(), 50.0);
  if (!ref || !spectrum || !viewer) return false;
  reference::BandContrasts contrasts;
  const double refMs = medianMs(repeats, [&] { ref = reference::JndReference::make(refView); });
  const double spectrumMs =
      medianMs(repeats, [&] { spectrum = reference::JndSpectrum::make(testView); });
  const double contrastMs =
      medianMs(repeats, [&] { contrasts = *reference::bandContrasts(*spectrum, *ref); });
  const double viewerMs = medianMs(
      repeats, [&] { viewer = reference::JndViewer::make(display, display.centrePx(), 50.0); });
  const double mapMs = medianMs(repeats, [&] {
    const auto map = reference::jndMap(contrasts, *viewer);
    (void)reference::summarizeJnd(*map, viewer->eccentricityDeg(), 4.0);
  });
  std::printf(
      "%dx%d: reference %.0f ms, test spectrum %.0f ms, band contrasts %.0f ms, viewer "
      "%.0f ms, map + summary %.0f ms; one more pair against a prepared reference "
      "and viewer: %.0f ms\n",
      size.x, size.y, refMs, spectrumMs, contrastMs, viewerMs, mapMs,
      spectrumMs + contrastMs + mapMs);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<glm::ivec2> sizes{{1280, 720}, {1920, 1080}};
  int repeats = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    int w = 0, h = 0;
    if (arg.rfind("--repeats=", 0) == 0) {
      repeats = std::max(1, std::atoi(arg.c_str() + 10));
    } else if (std::sscanf(arg.c_str(), "--size=%dx%d", &w, &h) == 2 && w > 0 && h > 0) {
      sizes = {{w, h}};
    } else {
      std::fprintf(stderr, "usage: jnd_cost [--size=WxH] [--repeats=N]\n");
      return 2;
    }
  }
  for (glm::ivec2 size : sizes)
    if (!measure(size, repeats)) return 1;
  return 0;
}
