#include "engine/reference/ao_temporal_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/ao/view_position.hpp"

namespace fovea::reference {
namespace {

core::Result<void> checkFrame(const AoTemporalReferenceFrame& f,
                              const AoTemporalReferenceSettings& s, bool needAo) {
  if (auto ok = checkGBufferView(f.gbuffer); !ok) return ok;
  const auto pixels =
      static_cast<std::size_t>(f.gbuffer.size.x) * static_cast<std::size_t>(f.gbuffer.size.y);
  if ((needAo && f.ao.size() != pixels) || f.samples.size() != pixels)
    return core::fail("AO temporal reference: ", f.ao.size(), " AO values and ", f.samples.size(),
                      " sample counts, expected ", pixels, " each");
  if (!f.rates.empty() && f.rates.size() != pixels)
    return core::fail("AO temporal reference: ", f.rates.size(), " rates, expected ", pixels);
  if (std::any_of(f.samples.begin(), f.samples.end(), [](int n) { return n < 1; }))
    return core::fail("AO temporal reference: a sample count below 1");
  if (s.cap < 1 || !(s.depthTolerance > 0.0) ||
      !(s.normalCosMin >= -1.0 && s.normalCosMin <= 1.0) || s.frameSampleDivisor < 1)
    return core::fail("AO temporal reference: cap ", s.cap, ", depth tolerance ", s.depthTolerance,
                      ", normal cosine ", s.normalCosMin, ", divisor ", s.frameSampleDivisor,
                      "; expected cap >= 1, tolerance > 0, cosine in [-1, 1], divisor >= 1");
  return {};
}

// Where each pixel's kept history is: the index of last frame's pixel, or
// -1 where there is none (rejected, off-screen, sky, budget rose, first frame).
struct Reprojection {
  std::vector<long> source;
  std::vector<double> viewZ;  // this frame's, 0: sky
  std::vector<int> rates;
};

core::Result<Reprojection> reproject(const AoTemporalReferenceFrame& f,
                                     const AoTemporalReferenceSettings& s,
                                     const AoTemporalReferenceState& state) {
  auto projection = ao::reversedZProjection(f.projection);
  if (!projection) return std::unexpected(projection.error());
  const glm::ivec2 size = f.gbuffer.size;
  const glm::dmat4 clipFromView(f.projection);
  const bool usable = state.valid && state.size == size && state.projection == clipFromView;
  // This frame's view space -> last frame's.
  const glm::dmat4 lastFromThis = state.view * glm::inverse(glm::dmat4(f.view));
  const auto pixels = f.samples.size();
  Reprojection r{std::vector<long>(pixels, -1), std::vector<double>(pixels, 0.0),
                 f.rates.empty() ? std::vector<int>(pixels, 1)
                                 : std::vector<int>(f.rates.begin(), f.rates.end())};
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(size.x) +
                            static_cast<std::size_t>(x);
      const double depth = f.gbuffer.depth[i];
      if (ao::isSkyDepth(depth)) continue;
      const glm::dvec3 position = ao::viewPositionFromDepth({x, y}, size, depth, *projection);
      r.viewZ[i] = position.z;
      if (!usable) continue;
      const glm::dvec4 last = lastFromThis * glm::dvec4(position, 1.0);
      const glm::dvec4 clip = clipFromView * last;
      if (!(last.z < 0.0 && clip.w > 0.0)) continue;
      const glm::dvec2 screen = (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * glm::dvec2(size);
      if (!(screen.x >= 0.0 && screen.y >= 0.0 && screen.x < size.x && screen.y < size.y)) continue;
      const std::size_t j =
          static_cast<std::size_t>(std::floor(screen.y)) * static_cast<std::size_t>(size.x) +
          static_cast<std::size_t>(std::floor(screen.x));
      const double lastZ = state.viewZ[j];
      const glm::dvec3 turned = glm::dmat3(lastFromThis) * glm::dvec3(f.gbuffer.normals[i]);
      const bool sameSurface = lastZ < 0.0 &&
                               std::abs(lastZ - last.z) <= s.depthTolerance * -last.z &&
                               glm::dot(turned, state.normals[j]) >= s.normalCosMin;
      const bool rose = f.samples[i] > state.samples[j] || r.rates[i] < state.rates[j];
      if (sameSurface && !rose && std::isfinite(state.ao[j])) r.source[i] = static_cast<long>(j);
    }
  return r;
}

// The count the estimator took at a pixel of budget n with h kept there (-1: none).
// Where n reaches this, nothing accumulates and nothing is reduced.
int fullQuality(const AoTemporalReferenceSettings& s) {
  return s.fullQualitySamples > 0 ? std::min(s.fullQualitySamples, s.cap) : s.cap;
}

int samplesUsed(int n, double h, const AoTemporalReferenceSettings& s) {
  const int d = s.frameSampleDivisor;
  if (d > 1 && h >= 0.0 && n < fullQuality(s) && h >= static_cast<double>(s.cap - n))
    return std::max(1, (n + d - 1) / d);
  return n;
}

std::vector<int> usedCounts(const AoTemporalReferenceFrame& f, const AoTemporalReferenceSettings& s,
                            const AoTemporalReferenceState& state, const Reprojection& r) {
  std::vector<int> used(f.samples.size());
  for (std::size_t i = 0; i < used.size(); ++i)
    used[i] =
        samplesUsed(f.samples[i],
                    r.source[i] < 0 ? -1.0 : state.count[static_cast<std::size_t>(r.source[i])], s);
  return used;
}

}  // namespace

core::Result<std::vector<int>> aoTemporalReferenceFrameSamples(
    const AoTemporalReferenceFrame& f, const AoTemporalReferenceSettings& s,
    const AoTemporalReferenceState& state) {
  if (auto ok = checkFrame(f, s, false); !ok) return std::unexpected(ok.error());
  auto r = reproject(f, s, state);
  if (!r) return std::unexpected(r.error());
  return usedCounts(f, s, state, *r);
}

core::Result<AoTemporalReferenceResult> aoTemporalReference(const AoTemporalReferenceFrame& f,
                                                            const AoTemporalReferenceSettings& s,
                                                            AoTemporalReferenceState& state) {
  if (auto ok = checkFrame(f, s, true); !ok) return std::unexpected(ok.error());
  auto r = reproject(f, s, state);
  if (!r) return std::unexpected(r.error());
  const auto pixels = f.ao.size();
  AoTemporalReferenceResult out{std::vector<double>(pixels), std::vector<double>(pixels, 0.0),
                                std::vector<double>(pixels), usedCounts(f, s, state, *r)};
  AoTemporalReferenceState next;
  next.valid = true;
  next.size = f.gbuffer.size;
  next.view = glm::dmat4(f.view);
  next.projection = glm::dmat4(f.projection);
  next.ao.resize(pixels);
  next.count.resize(pixels);
  next.viewZ = r->viewZ;
  next.samples.assign(f.samples.begin(), f.samples.end());
  next.rates = r->rates;
  next.normals.assign(f.gbuffer.normals.begin(), f.gbuffer.normals.end());
  for (std::size_t i = 0; i < pixels; ++i) {
    const auto used = static_cast<double>(out.samplesUsed[i]);
    double w = 0.0, past = 0.0;
    if (r->source[i] >= 0 && f.samples[i] < fullQuality(s)) {
      const auto j = static_cast<std::size_t>(r->source[i]);
      w = std::max(0.0, std::min(state.count[j], static_cast<double>(s.cap) - used));
      past = state.ao[j];
    }
    const double current = f.ao[i];
    const double result = w > 0.0 ? (past * w + current * used) / (w + used) : current;
    out.ao[i] = result;
    out.weight[i] = w;
    out.count[i] = w + used;
    next.ao[i] = result;
    next.count[i] = w + used;
  }
  state = std::move(next);
  return out;
}

}  // namespace fovea::reference
