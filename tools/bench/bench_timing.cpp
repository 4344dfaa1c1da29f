#include "tools/bench/bench_timing.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "engine/core/file.hpp"
#include "engine/core/median.hpp"
#include "engine/foveation/sample_budget.hpp"

namespace fovea::tools::bench {
namespace {

std::string number(double v, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

// "3–7", or "3, 5, 6" where frames are missing.
std::string frameRange(const std::vector<std::uint64_t>& frames) {
  if (frames.empty()) return "none";
  bool consecutive = true;
  for (std::size_t i = 1; i < frames.size(); ++i) consecutive &= frames[i] == frames[i - 1] + 1;
  if (consecutive)
    return frames.size() == 1
               ? std::to_string(frames[0])
               : std::to_string(frames.front()) + "–" + std::to_string(frames.back());
  std::string list;
  for (std::size_t i = 0; i < frames.size(); ++i)
    list += (i ? ", " : "") + std::to_string(frames[i]);
  return list;
}

double ratio(double reference, double mine) { return mine > 0.0 ? reference / mine : 0.0; }

// Every pass name in the rows, in the order the frames ran them.
std::vector<std::string> passNames(const std::vector<TimingRow>& rows) {
  std::vector<std::string> names;
  for (const auto& row : rows)
    for (const auto& pass : row.passes.passes)
      if (std::find(names.begin(), names.end(), pass.name) == names.end())
        names.push_back(pass.name);
  return names;
}

std::string cell(const TimingRow& row, const std::string& pass, int decimals) {
  const auto ms = row.passes.passMs(pass);
  return ms ? number(*ms, decimals) : "";
}

// "cathedral, camera 0, 320x180, gaze center (160, 90)"
std::string viewName(const TimingRow& r) {
  return r.scene + ", camera " + std::to_string(r.camera) + ", " + std::to_string(r.size.x) + "x" +
         std::to_string(r.size.y) + ", gaze " + r.gaze + " (" + number(r.gazePx.x, 0) + ", " +
         number(r.gazePx.y, 0) + ")";
}

std::string csvName(std::string name) {
  for (char& c : name)
    if (c == ' ') c = '_';
  return name;
}

std::string csv(const std::vector<TimingRow>& rows, const BenchMeta& meta) {
  const auto names = passNames(rows);
  std::ostringstream out;
  out << "scene,camera,width,height,gaze,gaze_x,gaze_y,method,estimator,mean_samples";
  for (const auto& name : names) out << ',' << csvName(name) << "_ms";
  out << ",estimator_ms,ao_chain_ms,frame_ms,estimator_ratio,ao_chain_ratio,frame_ratio,frames,"
         "first_timed_frame,last_timed_frame,warmup,timing_mode\n";
  for (const auto& r : rows) {
    out << r.scene << ',' << r.camera << ',' << r.size.x << ',' << r.size.y << ',' << r.gaze << ','
        << number(r.gazePx.x, 3) << ',' << number(r.gazePx.y, 3) << ',' << r.method << ','
        << passes::aoEstimatorName(r.estimator) << ',' << number(r.meanSamples, 4);
    for (const auto& name : names) out << ',' << cell(r, name, 6);
    out << ',' << number(r.estimatorMs, 6) << ',' << number(r.aoChainMs, 6) << ','
        << number(r.frameMs, 6) << ',' << number(r.estimatorRatio, 4) << ','
        << number(r.aoChainRatio, 4) << ',' << number(r.frameRatio, 4) << ',' << r.frames.size()
        << ',' << (r.frames.empty() ? 0 : r.frames.front()) << ','
        << (r.frames.empty() ? 0 : r.frames.back()) << ',' << meta.warmup << ',' << meta.timingMode
        << '\n';
  }
  return out.str();
}

std::string markdown(const std::vector<TimingRow>& rows, const BenchMeta& meta) {
  std::ostringstream out;
  out << "# fovea bench --timing-only\n\n"
      << "- context: " << meta.context << "\n- timing: " << meta.timingMode << "; " << meta.warmup
      << " warm-up frame(s) per method, not timed, then " << meta.frames
      << " timed, all methods interleaved in one process\n"
      << "- command: `" << meta.command << "`\n";
  if (!meta.complete) out << "- **interrupted**: only the finished configurations are here\n";
  out << "\nMilliseconds per pass are medians over the frames named in each heading (frame 1 is "
         "a method's first warm-up frame). `full-n`/`gaze-…` are the hemisphere estimator (pass "
         "`ssao`), `gtao-full-n`/`gtao-gaze-…` the horizon-based one (pass `gtao`). Ratios are "
         "the same estimator's full-32 median divided by the method's (> 1: faster): the "
         "estimator's pass, the AO chain (the AO input, the estimator's pass and the blur) and "
         "the frame.\n";
  const auto names = passNames(rows);
  std::map<std::string, std::vector<const TimingRow*>> groups;
  std::vector<std::string> order;
  for (const auto& r : rows) {
    const std::string key = viewName(r);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  for (const auto& key : order) {
    const TimingRow& first = *groups[key].front();
    out << "\n## " << key << ": "
        << gpu::describeTimedFrames(first.frames, static_cast<std::uint64_t>(meta.warmup))
        << "\n\n| method | mean N |";
    for (const auto& name : names) out << ' ' << name << " ms |";
    out << " frame ms | estimator ratio | AO chain ratio | frame ratio | timed frames |\n|---|---|";
    for (std::size_t i = 0; i < names.size(); ++i) out << "---|";
    out << "---|---|---|---|---|\n";
    for (const TimingRow* r : groups[key]) {
      out << "| " << r->method << " | " << number(r->meanSamples, 2) << " |";
      for (const auto& name : names) out << ' ' << cell(*r, name, 4) << " |";
      out << ' ' << number(r->frameMs, 4) << " | " << number(r->estimatorRatio, 3) << " | "
          << number(r->aoChainRatio, 3) << " | " << number(r->frameRatio, 3) << " | "
          << frameRange(r->frames) << " |\n";
    }
  }
  return out.str();
}

}  // namespace

std::vector<TimingRow> timingRows(const std::string& sceneName, std::size_t cameraIndex,
                                  glm::ivec2 size, const BenchGaze& gaze, int gazeIndex,
                                  const std::vector<Variant>& variants) {
  std::vector<TimingRow> rows;
  for (const auto& v : variants) {
    if (v.gaze >= 0 && v.gaze != gazeIndex) continue;
    TimingRow row;
    row.scene = sceneName;
    row.camera = static_cast<int>(cameraIndex);
    row.size = size;
    row.gaze = gaze.name;
    row.gazePx = gaze.px;
    row.method = v.label();
    row.estimator = v.estimator;
    row.meanSamples =
        v.gaze >= 0 ? foveation::meanSampleCount(v.budget, size.x, size.y) : v.samples;
    row.passes = gpu::medianTimings(v.timed);
    row.estimatorMs = core::median(v.estimatorMs);
    row.aoChainMs = core::median(v.aoChainMs);
    row.frameMs = core::median(v.frameMs);
    row.frames = v.timedFrames();
    rows.push_back(std::move(row));
  }
  // Each estimator against its own full budget.
  for (auto& r : rows) {
    const auto full32 = std::find_if(rows.begin(), rows.end(), [&](const TimingRow& f) {
      return f.method == methodLabel("full", kReferenceSamples, 0.0, r.estimator);
    });
    if (full32 == rows.end()) continue;
    r.estimatorRatio = ratio(full32->estimatorMs, r.estimatorMs);
    r.aoChainRatio = ratio(full32->aoChainMs, r.aoChainMs);
    r.frameRatio = ratio(full32->frameMs, r.frameMs);
  }
  return rows;
}

std::string timingTable(const std::vector<TimingRow>& rows, int warmup,
                        const std::string& timingMode) {
  if (rows.empty()) return "";
  const auto names = passNames(rows);
  std::ostringstream out;
  out << viewName(rows.front()) << ": ms per pass, "
      << gpu::describeTimedFrames(rows.front().frames, static_cast<std::uint64_t>(warmup))
      << "; timing mode: " << timingMode
      << "; ratios: the same estimator's full-32 median / this method's (> 1: faster)\n";
  char text[64];
  std::snprintf(text, sizeof text, "  %-16s %7s", "method", "mean N");
  out << text;
  for (const auto& name : names) {
    std::snprintf(text, sizeof text, " %10s", name.c_str());
    out << text;
  }
  out << "      frame |  est. ratio  AO chain ratio  frame ratio | frames\n";
  for (const auto& r : rows) {
    std::snprintf(text, sizeof text, "  %-16s %7.2f", r.method.c_str(), r.meanSamples);
    out << text;
    for (const auto& name : names) {
      std::snprintf(text, sizeof text, " %10s", cell(r, name, 3).c_str());
      out << text;
    }
    std::snprintf(text, sizeof text, " %10.3f | %11.3f %15.3f %12.3f | ", r.frameMs,
                  r.estimatorRatio, r.aoChainRatio, r.frameRatio);
    out << text;
    out << frameRange(r.frames) << "\n";
  }
  return out.str();
}

core::Result<void> writeTimingResults(const std::filesystem::path& dir,
                                      const std::vector<TimingRow>& rows, const BenchMeta& meta) {
  if (auto ok = core::writeFileAtomic(dir / "timing.csv", csv(rows, meta)); !ok) return ok;
  return core::writeFileAtomic(dir / "timing.md", markdown(rows, meta));
}

}  // namespace fovea::tools::bench
