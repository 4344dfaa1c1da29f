#include "game/screen_cover.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

namespace fovea::game {

double coveredShare(std::span<const ScreenRect> rects, glm::ivec2 size) {
  if (size.x <= 0 || size.y <= 0) return 0.0;
  const glm::dvec2 screen(size);
  std::vector<std::pair<glm::dvec2, glm::dvec2>> clipped;
  std::vector<double> xs;
  for (const ScreenRect& r : rects) {
    const glm::dvec2 lo = glm::clamp(r.minPx, glm::dvec2(0.0), screen);
    const glm::dvec2 hi = glm::clamp(r.maxPx, glm::dvec2(0.0), screen);
    if (hi.x <= lo.x || hi.y <= lo.y) continue;
    clipped.emplace_back(lo, hi);
    xs.push_back(lo.x);
    xs.push_back(hi.x);
  }
  std::sort(xs.begin(), xs.end());
  // Sweep the strips between consecutive x edges; in each, merge the y
  // intervals of the rectangles spanning it. A HUD has a handful of windows.
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double x0 = xs[i], x1 = xs[i + 1];
    if (x1 <= x0) continue;
    std::vector<std::pair<double, double>> ys;
    for (const auto& [lo, hi] : clipped)
      if (lo.x <= x0 && hi.x >= x1) ys.emplace_back(lo.y, hi.y);
    std::sort(ys.begin(), ys.end());
    double covered = 0.0, top = 0.0, bottom = -1.0;
    for (const auto& [y0, y1] : ys) {
      if (y0 > bottom) {
        if (bottom > top) covered += bottom - top;
        top = y0;
        bottom = y1;
      } else {
        bottom = std::max(bottom, y1);
      }
    }
    if (bottom > top) covered += bottom - top;
    area += covered * (x1 - x0);
  }
  return area / (screen.x * screen.y);
}

std::string describeCover(std::span<const ScreenRect> rects, glm::ivec2 size) {
  char text[160];
  std::snprintf(text, sizeof text, "%.1f %% of %dx%d", 100.0 * coveredShare(rects, size), size.x,
                size.y);
  std::string description = text;
  std::string separator = " (";
  for (const ScreenRect& r : rects) {
    const glm::dvec2 extent = r.maxPx - r.minPx;
    std::snprintf(text, sizeof text, "%s at %.0f,%.0f size %.0fx%.0f", r.name.c_str(), r.minPx.x,
                  r.minPx.y, extent.x, extent.y);
    description += separator + text;
    separator = ", ";
  }
  if (!rects.empty()) description += ")";
  return description;
}

}  // namespace fovea::game
