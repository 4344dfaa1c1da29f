#include "game/flicker_report.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace fovea::game {
namespace {

// JND values span 0 to tens with small values mattering: significant digits, not decimals.
std::string jnd(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string fixed(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", value);
  return text;
}

}  // namespace

std::string flickerCsv(const std::vector<FlickerRow>& rows) {
  std::ostringstream out;
  out << "frame,time_s,variant,p99,max,above1,pooled,changed_px,gaze_x,gaze_y,gaze_valid,"
         "s_multiplier,full_quality\n";
  for (const FlickerRow& r : rows) {
    out << r.frame << ',' << fixed(r.timeSec) << ',' << r.variant << ',' << jnd(r.p99) << ','
        << jnd(r.max) << ',' << jnd(r.above1) << ',' << jnd(r.pooled) << ',' << r.changedPx << ','
        << fixed(r.gaze.positionPx.x) << ',' << fixed(r.gaze.positionPx.y) << ','
        << (r.gaze.valid ? 1 : 0) << ',' << fixed(r.gaze.adjustment.scaleMultiplier) << ','
        << (r.gaze.adjustment.fullQuality ? 1 : 0) << '\n';
  }
  return out.str();
}

FlickerTally::FlickerTally(std::vector<std::string> variants, std::size_t pixelsPerVariant) {
  for (std::string& name : variants) {
    sums_.push_back({.variant = std::move(name)});
    pooled_.emplace_back(pixelsPerVariant, 0.99);
  }
}

void FlickerTally::add(std::size_t variant, const FlickerRow& row, std::span<const float> map) {
  VariantFlicker& s = sums_[variant];
  ++s.frames;
  s.meanP99 += row.p99;  // a sum until summaries()
  s.maxP99 = std::max(s.maxP99, row.p99);
  s.shareP99Above1 += row.p99 > 1.0 ? 1.0 : 0.0;
  s.max = std::max(s.max, row.max);
  pooled_[variant].add(map);
}

std::vector<VariantFlicker> FlickerTally::summaries() const {
  std::vector<VariantFlicker> out = sums_;
  for (std::size_t v = 0; v < out.size(); ++v) {
    if (out[v].frames == 0) continue;
    out[v].meanP99 /= out[v].frames;
    out[v].shareP99Above1 /= out[v].frames;
    out[v].pooledP99 = pooled_[v].value();
  }
  return out;
}

std::string describeFlicker(const std::vector<VariantFlicker>& variants, const std::string& header,
                            const std::string& check) {
  std::ostringstream out;
  out << header << '\n'
      << "flicker: JND of each frame against the frame before, seen from the frame's gaze\n"
      << "  (per frame: the 99th percentile over its pixels; 'all pixels': the nearest-rank\n"
      << "   99th percentile of every pixel of every frame pooled together)\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-10s %6s %10s %10s %12s %14s %10s\n", "variant", "frames",
                "mean p99", "max p99", "frames p99>1", "p99 all pixels", "max");
  out << line;
  for (const VariantFlicker& v : variants) {
    std::snprintf(line, sizeof line, "  %-10s %6d %10.4g %10.4g %11.1f%% %14.4g %10.4g\n",
                  v.variant.c_str(), v.frames, v.meanP99, v.maxP99, 100.0 * v.shareP99Above1,
                  v.pooledP99, v.max);
    out << line;
  }
  out << check << '\n';
  return out.str();
}

}  // namespace fovea::game
