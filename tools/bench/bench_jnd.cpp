#include "tools/bench/bench_jnd.hpp"

#include <array>
#include <cstdio>
#include <limits>
#include <optional>
#include <utility>

#include "engine/core/parallel.hpp"
#include "engine/reference/jnd.hpp"
#include "tools/bench/bench_images.hpp"

namespace fovea::tools::bench {
namespace {

// Each gaze's viewers: the default k first, then kJndKs.
constexpr std::size_t kViewersPerGaze = 1 + kJndKs.size();

using Viewers = std::vector<std::optional<reference::JndViewer>>;

reference::JndStats unmeasured() {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  return {.p99 = nan, .max = nan, .shareAbove1 = nan, .mean = nan, .pooled = nan, .pixels = 0};
}

JndColumns unmeasuredColumns() {
  JndColumns columns;
  reference::JndSummary summary{.all = unmeasured(), .byEccentricity = {}};
  summary.byEccentricity.fill(unmeasured());
  columns.lit.fill(summary);
  columns.ssao512ByK.fill(unmeasured());
  columns.ssao512Ao = unmeasured();
  return columns;
}

void warn(const std::string& what, const core::Error& error) {
  std::fprintf(stderr, "fovea bench: JND of %s: %s\n", what.c_str(), error.message.c_str());
}

// The reference images as the viewer sees them, with their local means.
struct ViewReferences {
  std::array<std::optional<reference::JndReference>, kReferenceNames.size()> lit;
  std::optional<reference::JndReference> ao;  // the 512-sample SSAO's AO alone
};

ViewReferences makeReferences(const References& refs, const reference::LitParts& lit,
                              const reference::DisplayModel& model) {
  ViewReferences out;
  core::parallelFor(refs.size() + 1, core::hardwareThreads(), [&](std::size_t i) {
    const bool aoAlone = i == refs.size();
    const std::vector<float>& ao = *refs[aoAlone ? kSsao512 : i];
    auto luminance = aoAlone ? reference::displayedAoLuminance(ao, model)
                             : reference::displayedFrameLuminance(lit, ao, model);
    auto made = luminance
                    ? reference::JndReference::make({lit.size.x, lit.size.y, *luminance})
                    : core::Result<reference::JndReference>(std::unexpected(luminance.error()));
    if (!made) {
      warn(std::string("the reference ") + kReferenceNames[aoAlone ? kSsao512 : i] +
               (aoAlone ? " (AO alone)" : ""),
           made.error());
      return;
    }
    (aoAlone ? out.ao : out.lit[i]) = std::move(*made);
  });
  return out;
}

// `perGaze` viewers for each gaze (the default k first, then kJndKs),
// adapted to `adaptingCdM2`: for the lit frames the 512-sample SSAO frame's
// mean luminance, for every method and reference alike, so that all rows
// are judged by one viewer per gaze; for the AO alone the AO view's own.
Viewers makeViewers(const foveation::DisplayGeometry& display, const std::vector<BenchGaze>& gazes,
                    double adaptingCdM2, std::size_t perGaze) {
  Viewers viewers(gazes.size() * perGaze);
  core::parallelFor(viewers.size(), core::hardwareThreads(), [&](std::size_t i) {
    reference::JndSettings settings;
    if (const std::size_t k = i % perGaze; k > 0) settings.k = kJndKs[k - 1];
    const BenchGaze& gaze = gazes[i / perGaze];
    auto made = reference::JndViewer::make(display, gaze.px, adaptingCdM2, settings);
    if (made)
      viewers[i] = std::move(*made);
    else
      warn("the viewer at " + gaze.name, made.error());
  });
  return viewers;
}

class VariantJnd {
 public:
  VariantJnd(Variant& v, const ViewReferences& refs, const Viewers& viewers,
             const Viewers& aoViewers, const std::vector<BenchGaze>& gazes,
             const std::filesystem::path& imageDir, const std::string& viewTag)
      : v_(v),
        refs_(refs),
        viewers_(viewers),
        aoViewers_(aoViewers),
        gazes_(gazes),
        imageDir_(imageDir),
        viewTag_(viewTag) {
    // (slot in v.jnd, gaze): a full-frame method at every gaze, GD-SSAO at its own.
    if (v.gaze < 0)
      for (std::size_t g = 0; g < gazes.size(); ++g) at_.emplace_back(g, g);
    else
      at_.emplace_back(0, static_cast<std::size_t>(v.gaze));
    v.jnd.assign(at_.size(), unmeasuredColumns());
  }

  void measure(const reference::LitParts& lit, const reference::DisplayModel& model) {
    size_ = lit.size;
    // The test image's transform once, for all three references.
    auto luminance = reference::displayedFrameLuminance(lit, v_.ao, model);
    auto spectrum = luminance
                        ? reference::JndSpectrum::make(view(*luminance))
                        : core::Result<reference::JndSpectrum>(std::unexpected(luminance.error()));
    if (!spectrum)
      warn(v_.label(), spectrum.error());
    else
      for (std::size_t r = 0; r < refs_.lit.size(); ++r)
        if (refs_.lit[r]) againstLit(*spectrum, r);
    if (!refs_.ao) return;
    auto aoLuminance = reference::displayedAoLuminance(v_.ao, model);
    if (!aoLuminance) return warn(v_.label() + " (AO alone)", aoLuminance.error());
    auto contrasts = reference::bandContrasts(view(*aoLuminance), *refs_.ao);
    if (!contrasts) return warn(v_.label() + " (AO alone)", contrasts.error());
    for (auto [slot, g] : at_)
      if (auto summary = evaluate(*contrasts, aoViewers_[g], "AO alone at " + gazes_[g].name))
        v_.jnd[slot].ssao512Ao = summary->first.all;
  }

 private:
  image::GrayView view(const std::vector<float>& luminance) const {
    return {size_.x, size_.y, luminance};
  }

  void againstLit(const reference::JndSpectrum& test, std::size_t r) {
    const std::string name = kReferenceNames[r];
    auto contrasts = reference::bandContrasts(test, *refs_.lit[r]);
    if (!contrasts) return warn(v_.label() + " vs " + name, contrasts.error());
    // The k ends of the range only against the 512-sample SSAO.
    const std::size_t viewers = r == kSsao512 ? kViewersPerGaze : 1;
    for (auto [slot, g] : at_)
      for (std::size_t k = 0; k < viewers; ++k) {
        auto summary =
            evaluate(*contrasts, viewers_[g * kViewersPerGaze + k], name + " at " + gazes_[g].name);
        if (!summary) continue;
        if (k > 0) {
          v_.jnd[slot].ssao512ByK[k - 1] = summary->first.all;
          continue;
        }
        v_.jnd[slot].lit[r] = summary->first;
        if (v_.isGazeS1() && (r == 0 || r == kSsao512)) {
          const auto file = imageDir_ / (viewTag_ + "_" + gazes_[g].name + "_" + v_.label() +
                                         "_jnd_" + name + ".png");
          if (auto ok = writeJndMap(file, summary->second, size_); !ok)
            warn(file.string(), ok.error());
        }
      }
  }

  // The summary and the map as `viewer` sees them (`against`: what and where, for warnings).
  std::optional<std::pair<reference::JndSummary, std::vector<float>>> evaluate(
      const reference::BandContrasts& contrasts, const std::optional<reference::JndViewer>& viewer,
      const std::string& against) const {
    if (!viewer) return std::nullopt;
    auto map = reference::jndMap(contrasts, *viewer);
    if (!map) {
      warn(v_.label() + " vs " + against, map.error());
      return std::nullopt;
    }
    auto summary =
        reference::summarizeJnd(*map, viewer->eccentricityDeg(), viewer->settings().pixelBeta);
    return std::pair{summary, std::move(*map)};
  }

  Variant& v_;
  const ViewReferences& refs_;
  const Viewers& viewers_;
  const Viewers& aoViewers_;  // one per gaze, adapted to the AO view
  const std::vector<BenchGaze>& gazes_;
  const std::filesystem::path& imageDir_;
  const std::string& viewTag_;
  std::vector<std::pair<std::size_t, std::size_t>> at_;
  glm::ivec2 size_{0};
};

}  // namespace

void measureJnd(std::vector<Variant>& variants, const References& refs,
                const reference::LitParts& lit, const foveation::DisplayGeometry& display,
                const std::vector<BenchGaze>& gazes, const std::filesystem::path& imageDir,
                const std::string& viewTag) {
  const reference::DisplayModel model{};
  const ViewReferences references = makeReferences(refs, lit, model);
  const double adapting = references.lit[kSsao512] ? references.lit[kSsao512]->meanCdM2() : 0.0;
  const Viewers viewers = references.lit[kSsao512]
                              ? makeViewers(display, gazes, adapting, kViewersPerGaze)
                              : Viewers(gazes.size() * kViewersPerGaze);
  // The AO alone is a brighter picture than the lit frame: its viewer adapts to it.
  const Viewers aoViewers = references.ao
                                ? makeViewers(display, gazes, references.ao->meanCdM2(), 1)
                                : Viewers(gazes.size());
  core::parallelFor(variants.size(), core::hardwareThreads(), [&](std::size_t i) {
    VariantJnd(variants[i], references, viewers, aoViewers, gazes, imageDir, viewTag)
        .measure(lit, model);
  });
}

}  // namespace fovea::tools::bench
