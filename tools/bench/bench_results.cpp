#include "tools/bench/bench_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "engine/core/file.hpp"

namespace fovea::tools {
namespace {

std::string number(double v, int precision = 6) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", precision, v);
  return text;
}

// JSON has no infinity: PSNR of identical images is written as null.
nlohmann::json jsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

const char* bandName(std::size_t band) {
  static const char* names[] = {"0-2", "2-5", "5-10", "10-20", "20+"};
  return names[band];
}

// "0.03", "0.057": kJndKs as the column names and JSON keys write them.
std::string kName(double k) { return number(k, 3); }

nlohmann::json jndJson(const reference::JndStats& s, bool whole) {
  nlohmann::json j{{"p99", jsonNumber(s.p99)},
                   {"above1", jsonNumber(s.shareAbove1)},
                   {"pooled", jsonNumber(s.pooled)}};
  if (whole) {
    j["max"] = jsonNumber(s.max);
    j["mean"] = jsonNumber(s.mean);
  }
  return j;
}

std::string csv(const std::vector<BenchRow>& rows) {
  std::ostringstream out;
  out << "scene,camera,width,height,gaze,gaze_x,gaze_y,method,estimator,label,samples,scale,"
         "mean_samples,estimator_ms,blur_ms,ao_ms,frame_ms,ao_ratio,frame_ratio,frames,timing,"
         "frame_cpu_ms,frame_cpu_"
         "ratio,whitespot_raw_rmse_vs_"
         "full32,whitespot_pixels";
  for (const char* ref : kReferenceNames) {
    out << ',' << ref << "_rmse," << ref << "_bias," << ref << "_mae," << ref << "_psnr," << ref
        << "_ssim," << ref << "_whitespot_rmse," << ref << "_visible_rmse";
    for (std::size_t b = 0; b < reference::kBandEdgesDeg.size(); ++b)
      out << ',' << ref << "_band_" << bandName(b) << "_rmse";
  }
  for (const char* ref : kReferenceNames)
    out << ',' << ref << "_jnd_p99," << ref << "_jnd_max," << ref << "_jnd_above1," << ref
        << "_jnd_mean," << ref << "_jnd_pooled";
  for (double k : kJndKs)
    out << ",ssao512_jnd_p99_k" << kName(k) << ",ssao512_jnd_above1_k" << kName(k)
        << ",ssao512_jnd_pooled_k" << kName(k);
  out << ",ssao512_aojnd_p99,ssao512_aojnd_above1,ssao512_aojnd_pooled";
  for (std::size_t b = 0; b < reference::kJndEccentricityBands; ++b)
    out << ",ssao512_jnd_band_" << bandName(b) << "_p99,ssao512_jnd_band_" << bandName(b)
        << "_above1";
  out << ",first_timed_frame,last_timed_frame\n";
  for (const auto& r : rows) {
    out << r.scene << ',' << r.camera << ',' << r.width << ',' << r.height << ',' << r.gaze << ','
        << number(r.gazeX) << ',' << number(r.gazeY) << ',' << r.method << ','
        << passes::aoEstimatorName(r.estimator) << ',' << r.label() << ',' << r.samples << ','
        << number(r.scale) << ',' << number(r.meanSamples) << ',' << number(r.estimatorMs) << ','
        << number(r.blurMs) << ',' << number(r.aoMs) << ',' << number(r.frameMs) << ','
        << number(r.aoRatio) << ',' << number(r.frameRatio) << ',' << r.frames << ','
        << r.timingMode << ',' << number(r.frameCpuMs) << ',' << number(r.frameCpuRatio) << ','
        << number(r.whiteSpotRawRmse) << ',' << r.whiteSpotPixels;
    for (const auto& e : r.errors) {
      out << ',' << number(e.global.rmse) << ',' << number(e.meanBias) << ','
          << number(e.global.mae) << ',' << number(e.global.psnrDb) << ',' << number(e.global.ssim)
          << ',' << number(e.foveated.whiteSpotRmse) << ',' << number(e.foveated.visibleRmse);
      for (const auto& band : e.foveated.bands) out << ',' << number(band.rmse);
    }
    for (const auto& j : r.jnd.lit)
      out << ',' << number(j.all.p99) << ',' << number(j.all.max) << ','
          << number(j.all.shareAbove1) << ',' << number(j.all.mean) << ',' << number(j.all.pooled);
    for (const auto& j : r.jnd.ssao512ByK)
      out << ',' << number(j.p99) << ',' << number(j.shareAbove1) << ',' << number(j.pooled);
    const auto& ao = r.jnd.ssao512Ao;
    out << ',' << number(ao.p99) << ',' << number(ao.shareAbove1) << ',' << number(ao.pooled);
    for (const auto& band : r.jnd.lit[kSsao512].byEccentricity)
      out << ',' << number(band.p99) << ',' << number(band.shareAbove1);
    out << ',' << r.firstTimedFrame << ',' << r.lastTimedFrame << '\n';
  }
  return out.str();
}

nlohmann::json json(const std::vector<BenchRow>& rows, const BenchMeta& meta) {
  nlohmann::json j;
  j["context"] = meta.context;
  j["timing_mode"] = meta.timingMode;
  j["frames"] = meta.frames;
  j["warmup"] = meta.warmup;
  j["rays_per_pixel"] = meta.rays;
  j["command"] = meta.command;
  j["complete"] = meta.complete;
  auto& list = j["rows"] = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json row{{"scene", r.scene},
                       {"camera", r.camera},
                       {"width", r.width},
                       {"height", r.height},
                       {"gaze", r.gaze},
                       {"gaze_px", {r.gazeX, r.gazeY}},
                       {"method", r.method},
                       {"estimator", passes::aoEstimatorName(r.estimator)},
                       {"label", r.label()},
                       {"samples", r.samples},
                       {"scale", r.scale},
                       {"mean_samples", r.meanSamples},
                       {"estimator_ms", r.estimatorMs},
                       {"blur_ms", r.blurMs},
                       {"ao_ms", r.aoMs},
                       {"frame_ms", r.frameMs},
                       {"ao_ratio", r.aoRatio},
                       {"frame_ratio", r.frameRatio},
                       {"frames", r.frames},
                       {"first_timed_frame", r.firstTimedFrame},
                       {"last_timed_frame", r.lastTimedFrame},
                       {"timing", r.timingMode}};
    row["whitespot_raw_rmse_vs_full32"] = jsonNumber(r.whiteSpotRawRmse);
    row["whitespot_pixels"] = r.whiteSpotPixels;
    row["frame_cpu_ms"] = r.frameCpuMs;
    row["frame_cpu_ratio"] = r.frameCpuRatio;
    for (std::size_t k = 0; k < kReferenceNames.size(); ++k) {
      const ErrorSet& e = r.errors[k];
      nlohmann::json bands = nlohmann::json::object();
      for (std::size_t b = 0; b < e.foveated.bands.size(); ++b)
        bands[bandName(b)] = {{"rmse", e.foveated.bands[b].rmse},
                              {"mae", e.foveated.bands[b].mae},
                              {"pixels", e.foveated.bands[b].pixels}};
      row["errors"][kReferenceNames[k]] = {{"rmse", e.global.rmse},
                                           {"bias", e.meanBias},
                                           {"mae", e.global.mae},
                                           {"max_abs", e.global.maxAbs},
                                           {"psnr_db", jsonNumber(e.global.psnrDb)},
                                           {"ssim", e.global.ssim},
                                           {"whitespot_rmse", e.foveated.whiteSpotRmse},
                                           {"whitespot_max_abs", e.foveated.whiteSpotMaxAbs},
                                           {"whitespot_pixels", e.foveated.whiteSpotPixels},
                                           {"visible_rmse", e.foveated.visibleRmse},
                                           {"bands", bands}};
      row["jnd"][kReferenceNames[k]] = jndJson(r.jnd.lit[k].all, true);
    }
    auto& jndBands = row["jnd"]["ssao512"]["bands"] = nlohmann::json::object();
    for (std::size_t b = 0; b < reference::kJndEccentricityBands; ++b) {
      const auto& band = r.jnd.lit[kSsao512].byEccentricity[b];
      jndBands[bandName(b)] = {{"p99", jsonNumber(band.p99)},
                               {"above1", jsonNumber(band.shareAbove1)},
                               {"pixels", band.pixels}};
    }
    for (std::size_t k = 0; k < kJndKs.size(); ++k)
      row["jnd_k"]["ssao512"][kName(kJndKs[k])] = jndJson(r.jnd.ssao512ByK[k], false);
    row["jnd_ao"]["ssao512"] = jndJson(r.jnd.ssao512Ao, false);
    list.push_back(row);
  }
  return j;
}

// report.md's lead: per view (scene, camera, size), each estimator at full
// budget (full-32) and gaze-dependent (gaze-s1) at the centre gaze (or the
// view's first gaze where the centre was not run).
std::string estimatorTables(const std::vector<BenchRow>& rows) {
  std::vector<std::string> views;
  std::map<std::string, std::vector<const BenchRow*>> byView;
  for (const auto& r : rows) {
    std::ostringstream key;
    key << r.scene << ", camera " << r.camera << ", " << r.width << "x" << r.height;
    if (!byView.count(key.str())) views.push_back(key.str());
    byView[key.str()].push_back(&r);
  }
  std::ostringstream out;
  out << "\n## Estimators at full budget and gaze\n\n"
         "Per view: each estimator's full-frame 32-sample row and its gaze-dependent s = 1 "
         "row (Nmax 32) at the centre gaze. RMSE and mean bias (method − reference: > 0 is "
         "too open) of the blurred AO against ray-traced AO and against the screen-space "
         "ground truth (the depth buffer's own surface marched with the ray-traced "
         "reference's rays: what a screen-space estimator could reach); the AO chain time "
         "(AO input + estimator + blur) and its ratio to the same estimator's full-32; the "
         "raw white-spot error against the same estimator's full-32 (0: the same samples); "
         "the JND against ray-traced AO (against the 512-sample SSAO it would judge GTAO by how "
         "far it is from SSAO).\n";
  for (const auto& view : views) {
    const auto& viewRows = byView[view];
    const bool hasCenter = std::any_of(viewRows.begin(), viewRows.end(),
                                       [](const BenchRow* r) { return r->gaze == "center"; });
    const std::string gaze = hasCenter ? "center" : viewRows.front()->gaze;
    std::vector<passes::AoEstimator> estimators;
    for (const BenchRow* r : viewRows)
      if (std::find(estimators.begin(), estimators.end(), r->estimator) == estimators.end())
        estimators.push_back(r->estimator);
    out << "\n### " << view << ", gaze " << gaze << "\n\n"
        << "| estimator | method | mean N | AO chain ms | AO ratio | RMSE vs ray-traced | bias "
           "vs ray-traced | RMSE vs screen-space GT | bias vs screen-space GT | white spot raw | "
           "JND p99 vs ray-traced | above-1 JND % | pooled JND |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (passes::AoEstimator e : estimators)
      for (const std::string& label :
           {methodLabel("full", 32, 0.0, e), methodLabel("gaze", 32, 1.0, e)}) {
        const auto found = std::find_if(viewRows.begin(), viewRows.end(), [&](const BenchRow* r) {
          return r->gaze == gaze && r->label() == label;
        });
        if (found == viewRows.end()) continue;
        const BenchRow& r = **found;
        const reference::JndStats& jnd = r.jnd.lit[kRaytraced].all;
        out << "| " << passes::aoEstimatorName(e) << " | " << label << " | "
            << number(r.meanSamples, 4) << " | " << number(r.aoMs, 4) << " | "
            << number(r.aoRatio, 3) << " | " << number(r.errors[kRaytraced].global.rmse, 3) << " | "
            << number(r.errors[kRaytraced].meanBias, 3) << " | "
            << number(r.errors[kHeightfield].global.rmse, 3) << " | "
            << number(r.errors[kHeightfield].meanBias, 3) << " | " << number(r.whiteSpotRawRmse, 3)
            << " | " << number(jnd.p99, 3) << " | " << number(100.0 * jnd.shareAbove1, 3) << " | "
            << number(jnd.pooled, 3) << " |\n";
      }
  }
  return out.str();
}

std::string report(const std::vector<BenchRow>& rows, const BenchMeta& meta) {
  std::ostringstream out;
  out << "# fovea bench report\n\n"
      << "- context: " << meta.context << "\n- timing: " << meta.timingMode << " (median of "
      << meta.frames << " frames after " << meta.warmup
      << " warm-up frames, all methods interleaved in one process; each table names the "
         "frames its times are from, 1 being a method's first warm-up frame)\n"
      << "- ground truth: ray-traced AO, " << meta.rays
      << " rays per pixel (Embree); screen-space ground truth: the same rays marched "
         "through the depth buffer (height-field AO)\n"
      << "- command: `" << meta.command << "`\n";
  if (!meta.complete) out << "- **interrupted**: only the finished configurations are here\n";
  out << "\nMethods: `full-n` and `gaze-…` are the hemisphere estimator (the paper's SSAO), "
         "`gtao-full-n` and `gtao-gaze-…` the horizon-based one; each estimator's ratios and "
         "raw white-spot errors are against its own full-32 (`full-32`, `gtao-full-32`). "
         "Ratios are the full-frame 32-sample time of the same estimator divided by the "
         "method's (> 1: faster). "
         "The paper reports frame-rate ratios of 1.59× (Sibenik) and 1.56× (dragon) for "
         "GD-SSAO against full 32-sample SSAO on a GPU. Errors are RMSE of the blurred AO "
         "(docs/metrics.md); *white spot* is the RMSE where N(E) = Nmax (raw: before the "
         "blur, against full-n for GD-SSAO with Nmax = n, nan where full-n is not measured), "
         "*visible* the RMSE after low-pass filtering at fc(E). *JND* compares the displayed lit "
         "frame with the "
         "method's AO against the same frame with the 512-sample SSAO, in just-noticeable "
         "differences at the gaze (docs/metrics.md, \"What the viewer sees\"): its 99th "
         "percentile, the share of pixels above 1 JND and the Minkowski-pooled JND. "
         "*bias* is the mean of method − reference (> 0: too open); *screen-space GT* the "
         "height-field AO.\n";
  out << estimatorTables(rows);
  std::map<std::string, std::vector<const BenchRow*>> groups;
  std::vector<std::string> order;
  for (const auto& r : rows) {
    std::ostringstream key;
    key << r.scene << ", camera " << r.camera << ", " << r.width << "x" << r.height << ", gaze "
        << r.gaze << " (" << number(r.gazeX, 5) << ", " << number(r.gazeY, 5) << ")";
    if (!groups.count(key.str())) order.push_back(key.str());
    groups[key.str()].push_back(&r);
  }
  for (const auto& key : order) {
    out << "\n## " << key << "\n\ntimes: " << groups[key].front()->timedFrames << "\n\n"
        << "| method | mean N | AO ms | frame ms | AO ratio | frame ratio | frame CPU ratio | "
           "paper | "
           "err vs full32 | white spot vs full32 (raw / blurred) | visible vs full32 | err vs "
           "ssao512 | "
           "err vs ray-traced | bias vs ray-traced | visible vs ray-traced | SSIM vs ray-traced | "
           "err vs screen-space GT | bias vs screen-space GT | JND p99 vs "
           "SSAO-512 | above-1 JND % vs SSAO-512 | pooled JND vs SSAO-512 |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
           "\n";
    for (const BenchRow* r : groups[key]) {
      const bool paperRow = r->method == "gaze" && r->samples == 32 && r->scale == 1.0 &&
                            r->estimator == passes::AoEstimator::hemisphere;
      const reference::JndStats& jnd = r->jnd.lit[kSsao512].all;
      const std::string paper =
          paperRow ? (r->scene.find("dragon") != std::string::npos ? "1.56" : "1.59") : "";
      out << "| " << r->label() << " | " << number(r->meanSamples, 4) << " | " << number(r->aoMs, 4)
          << " | " << number(r->frameMs, 4) << " | " << number(r->aoRatio, 3) << " | "
          << number(r->frameRatio, 3) << " | " << number(r->frameCpuRatio, 3) << " | " << paper
          << " | " << number(r->errors[0].global.rmse, 3) << " | " << number(r->whiteSpotRawRmse, 3)
          << " / " << number(r->errors[0].foveated.whiteSpotRmse, 3) << " | "
          << number(r->errors[0].foveated.visibleRmse, 3) << " | "
          << number(r->errors[1].global.rmse, 3) << " | "
          << number(r->errors[kRaytraced].global.rmse, 3) << " | "
          << number(r->errors[kRaytraced].meanBias, 3) << " | "
          << number(r->errors[kRaytraced].foveated.visibleRmse, 3) << " | "
          << number(r->errors[kRaytraced].global.ssim, 4) << " | "
          << number(r->errors[kHeightfield].global.rmse, 3) << " | "
          << number(r->errors[kHeightfield].meanBias, 3) << " | " << number(jnd.p99, 3) << " | "
          << number(100.0 * jnd.shareAbove1, 3) << " | " << number(jnd.pooled, 3) << " |\n";
    }
  }
  out << "\nPlots (tools/plot_bench.py): `plots/error_vs_time_*.png` (error against AO-pass "
         "time, one curve per method, for each error measure), `images/*roi.png` (the region "
         "of interest), `plots/crops_*.png` (AO at the fovea and in the periphery).\n";
  return out.str();
}

}  // namespace

std::string methodLabel(const std::string& method, int samples, double scale,
                        passes::AoEstimator estimator) {
  // The hemisphere estimator's labels are those of the results before GTAO.
  const std::string prefix = estimator == passes::AoEstimator::hemisphere
                                 ? ""
                                 : std::string(passes::aoEstimatorName(estimator)) + "-";
  if (method == "full" || method == "half" || method == "full-temporal" ||
      method == "half-temporal")
    return prefix + method + "-" + std::to_string(samples);
  // gaze, multirate: gaze-s1, multirate-s1.5, gaze-s1-n8
  const std::string label = prefix + method + "-s" + number(scale, 3);
  // The paper's Nmax = 32 keeps the short label the tables and plots know.
  return samples == 32 ? label : label + "-n" + std::to_string(samples);
}

core::Result<void> writeBenchResults(const std::filesystem::path& dir,
                                     const std::vector<BenchRow>& rows, const BenchMeta& meta) {
  if (auto ok = core::writeFileAtomic(dir / "results.csv", csv(rows)); !ok) return ok;
  if (auto ok = core::writeFileAtomic(dir / "results.json", json(rows, meta).dump(1)); !ok)
    return ok;
  return core::writeFileAtomic(dir / "report.md", report(rows, meta));
}

}  // namespace fovea::tools
