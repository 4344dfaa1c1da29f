#include "engine/reference/ao_temporal_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/ao/view_position.hpp"

namespace fovea::reference {
namespace {

core::Result<void> checkFrame(const AoTemporalReferenceFrame& f,
                              const AoTemporalReferenceSettings& s) {
  if (auto ok = checkGBufferView(f.gbuffer); !ok) return ok;
  const auto pixels =
      static_cast<std::size_t>(f.gbuffer.size.x) * static_cast<std::size_t>(f.gbuffer.size.y);
  if (f.ao.size() != pixels || f.samples.size() != pixels)
    return core::fail("AO temporal reference: ", f.ao.size(), " AO values and ", f.samples.size(),
                      " sample counts, expected ", pixels, " each");
  if (!f.rates.empty() && f.rates.size() != pixels)
    return core::fail("AO temporal reference: ", f.rates.size(), " rates, expected ", pixels);
  if (std::any_of(f.samples.begin(), f.samples.end(), [](int n) { return n < 1; }))
    return core::fail("AO temporal reference: a sample count below 1");
  if (s.cap < 1 || !(s.depthTolerance > 0.0) || !(s.normalCosMin >= -1.0 && s.normalCosMin <= 1.0))
    return core::fail("AO temporal reference: cap ", s.cap, ", depth tolerance ", s.depthTolerance,
                      ", normal cosine ", s.normalCosMin,
                      "; expected cap >= 1, tolerance > 0, cosine in [-1, 1]");
  return {};
}

}  // namespace

core::Result<AoTemporalReferenceResult> aoTemporalReference(const AoTemporalReferenceFrame& f,
                                                            const AoTemporalReferenceSettings& s,
                                                            AoTemporalReferenceState& state) {
  if (auto ok = checkFrame(f, s); !ok) return std::unexpected(ok.error());
  auto projection = ao::reversedZProjection(f.projection);
  if (!projection) return std::unexpected(projection.error());
  const glm::ivec2 size = f.gbuffer.size;
  const glm::dmat4 clipFromView(f.projection);
  const bool usable = state.valid && state.size == size && state.projection == clipFromView;
  // This frame's view space → last frame's.
  const glm::dmat4 lastFromThis = state.view * glm::inverse(glm::dmat4(f.view));
  const auto pixels = f.ao.size();

  AoTemporalReferenceResult out{std::vector<double>(pixels), std::vector<double>(pixels, 0.0),
                                std::vector<double>(pixels)};
  AoTemporalReferenceState next;
  next.valid = true;
  next.size = size;
  next.view = glm::dmat4(f.view);
  next.projection = clipFromView;
  next.ao.resize(pixels);
  next.count.resize(pixels);
  next.viewZ.assign(pixels, 0.0);
  next.samples.assign(f.samples.begin(), f.samples.end());
  next.rates = f.rates.empty() ? std::vector<int>(pixels, 1)
                               : std::vector<int>(f.rates.begin(), f.rates.end());
  next.normals.resize(pixels);

  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(size.x) +
                            static_cast<std::size_t>(x);
      const double depth = f.gbuffer.depth[i];
      const glm::dvec3 normal(f.gbuffer.normals[i]);
      const auto n = static_cast<double>(f.samples[i]);
      const bool sky = ao::isSkyDepth(depth);
      const glm::dvec3 position =
          sky ? glm::dvec3(0.0) : ao::viewPositionFromDepth({x, y}, size, depth, *projection);
      next.viewZ[i] = sky ? 0.0 : position.z;
      next.normals[i] = normal;

      double w = 0.0, past = 0.0;
      if (usable && !sky) {
        const glm::dvec4 last = lastFromThis * glm::dvec4(position, 1.0);
        const glm::dvec4 clip = clipFromView * last;
        if (last.z < 0.0 && clip.w > 0.0) {
          const glm::dvec2 screen = (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * glm::dvec2(size);
          if (screen.x >= 0.0 && screen.y >= 0.0 && screen.x < size.x && screen.y < size.y) {
            const std::size_t j =
                static_cast<std::size_t>(std::floor(screen.y)) * static_cast<std::size_t>(size.x) +
                static_cast<std::size_t>(std::floor(screen.x));
            const double lastZ = state.viewZ[j];
            const glm::dvec3 turned = glm::dmat3(lastFromThis) * normal;
            const bool sameSurface = lastZ < 0.0 &&
                                     std::abs(lastZ - last.z) <= s.depthTolerance * -last.z &&
                                     glm::dot(turned, state.normals[j]) >= s.normalCosMin;
            const bool rose = f.samples[i] > state.samples[j] || next.rates[i] < state.rates[j];
            if (sameSurface && !rose && std::isfinite(state.ao[j])) {
              w = std::max(0.0, std::min(state.count[j], static_cast<double>(s.cap) - n));
              past = state.ao[j];
            }
          }
        }
      }
      const double current = f.ao[i];
      const double result = w > 0.0 ? (past * w + current * n) / (w + n) : current;
      out.ao[i] = result;
      out.weight[i] = w;
      out.count[i] = w + n;
      next.ao[i] = result;
      next.count[i] = w + n;
    }
  state = std::move(next);
  return out;
}

}  // namespace fovea::reference
