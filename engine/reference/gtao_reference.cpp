#include "engine/reference/gtao_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/ao/gtao_work.hpp"
#include "engine/ao/view_position.hpp"
#include "engine/core/parallel.hpp"

// Written from the GTAO integral (docs/ssao.md "Horizon-based AO"). Directions
// from P in the hemisphere around N are parametrised by slices: a slice is a
// plane through the eye ray V, and a direction in it is V·cos θ + T·sin θ
// (θ from V, positive towards the slice's +T side). The area element on the
// sphere is |sin θ| dθ dφ, and N·ω = ℓ·cos(θ − γ) with n_p = N projected into
// the slice (length ℓ, angle γ from V). So AO = (1/π)∫ dφ ℓ ∫ visible(θ)
// cos(θ − γ)|sin θ| dθ, and with a horizon on each side the inner integral
// runs over [θ₋, θ₊]. Here it is integrated numerically, by Gauss–Legendre on
// each side of θ = 0 (where |sin θ| has its kink), so the shader's closed form
// is checked, not copied.

namespace fovea::reference {
namespace {

constexpr double pi = std::numbers::pi;

// Gauss–Legendre nodes and weights on [−1, 1]. The integrand on each side of
// θ = 0 is ±½(sin(2θ − γ) + sin γ), an entire function over an interval of at
// most π: 20 nodes leave only rounding (the error term
// (b−a)^{2n+1}(n!)⁴ / ((2n+1)((2n)!)³) · max|f^{(2n)}| is about 1e-39 for
// n = 20, b − a = π, |f^{(2n)}| ≤ 2^{2n−1}).
constexpr int gaussLegendreNodes = 20;

struct GaussLegendre {
  double node[gaussLegendreNodes];
  double weight[gaussLegendreNodes];
};

GaussLegendre makeGaussLegendre() {
  GaussLegendre rule{};
  const int n = gaussLegendreNodes;
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the usual first guess for the i-th root.
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;  // P_0, P_1, then the recurrence up to P_n
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.node[i] = x;
    rule.weight[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}

const GaussLegendre& gaussLegendre() {
  static const GaussLegendre rule = makeGaussLegendre();
  return rule;
}

// ∫_a^b cos(θ − γ)|sin θ| dθ for an interval on one side of θ = 0.
double integrateOneSide(double a, double b, double gamma) {
  const GaussLegendre& rule = gaussLegendre();
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < gaussLegendreNodes; ++i) {
    const double theta = mid + half * rule.node[i];
    sum += rule.weight[i] * std::cos(theta - gamma) * std::abs(std::sin(theta));
  }
  return half * sum;
}

// A unit normal; zero or non-finite ones become +Z, as the octahedral
// encoding (and so the decoded AO input the shader reads) makes them.
glm::dvec3 unitNormal(const glm::vec3& stored) {
  const glm::dvec3 n(stored);
  const double length = glm::length(n);
  if (!std::isfinite(length) || !(length > 0.0)) return {0.0, 0.0, 1.0};
  return n / length;
}

core::Result<void> checkSettings(const GBufferView& g, const GtaoReferenceSettings& s) {
  if (!(s.radiusM > 0.0) || !std::isfinite(s.radiusM))
    return core::fail("GTAO radius ", s.radiusM, " m is not a positive finite number");
  if (!(s.falloffFraction >= 0.0 && s.falloffFraction <= 2.0))
    return core::fail("GTAO falloff fraction ", s.falloffFraction, " is outside [0, 2]");
  if (!(s.thicknessBlend >= 0.0 && s.thicknessBlend < 1.0))
    return core::fail("GTAO thickness blend ", s.thicknessBlend, " is outside [0, 1)");
  if (!(s.thicknessM >= 0.0) || std::isinf(s.thicknessM))
    return core::fail("GTAO thickness ", s.thicknessM, " m is not a finite number >= 0");
  if (s.sampleCount < 1 || s.sampleCount > ao::gtaoMaxSamples)
    return core::fail("GTAO sample count ", s.sampleCount, " is outside [1, ", ao::gtaoMaxSamples,
                      "]");
  if (!s.perPixelSampleCount.empty() && s.perPixelSampleCount.size() != g.depth.size())
    return core::fail("GTAO per-pixel sample counts hold ", s.perPixelSampleCount.size(),
                      " values, expected ", g.depth.size(), " (one per pixel)");
  if (s.slices < 0)
    return core::fail("GTAO slices ", s.slices, " is negative (0: from the sample count)");
  if (s.stepsPerSide < 0)
    return core::fail("GTAO steps per side ", s.stepsPerSide,
                      " is negative (0: from the sample count)");
  return {};
}

struct Frame {
  const GBufferView& g;
  ao::ReversedZProjection projection;  // by value: makeFrame returns the frame
  const GtaoReferenceSettings& s;
  glm::dvec2 screenScale, screenOffset;  // A and B of the sparse projection
};

std::size_t indexOf(glm::ivec2 pixel, glm::ivec2 size) {
  return static_cast<std::size_t>(pixel.y) * static_cast<std::size_t>(size.x) +
         static_cast<std::size_t>(pixel.x);
}

// Step 6's sample: where the eye ray through screen point q meets the stored
// surface of the texel q lies in. Returns false for a sky texel.
bool samplePoint(const Frame& f, glm::dvec2 q, glm::dvec3& x) {
  const glm::ivec2 texel(static_cast<int>(std::floor(q.x)), static_cast<int>(std::floor(q.y)));
  const std::size_t i = indexOf(texel, f.g.size);
  const double depth = f.g.depth[i];
  if (ao::isSkyDepth(depth)) return false;
  const glm::dvec3 surface = ao::viewPositionFromDepth(texel, f.g.size, depth, f.projection);
  const glm::dvec3 normal = unitNormal(f.g.normals[i]);
  const glm::dvec3 ray((q - f.screenOffset) / f.screenScale, -1.0);
  const double facing = glm::dot(ray, normal);
  if (std::abs(facing) > 1e-6 * glm::length(ray)) {
    const double along = glm::dot(surface, normal) / facing;
    if (along > 0.0) {  // in front of the eye
      x = ray * along;
      return true;
    }
  }
  x = ray * std::abs(surface.z);  // the texel's depth on that ray
  return true;
}

// GTAO at `pixel` with the noise of `noisePixel` (the pixel itself, or on a
// rate grid the sample standing for it).
double gtaoPixel(const Frame& f, glm::ivec2 pixel, glm::ivec2 noisePixel) {
  const GtaoReferenceSettings& s = f.s;
  const std::size_t index = indexOf(pixel, f.g.size);
  const double depth = f.g.depth[index];
  // 1. Sky; the view position, the normal facing the eye, the view direction.
  if (ao::isSkyDepth(depth)) return 1.0;
  const glm::dvec3 p = ao::viewPositionFromDepth(pixel, f.g.size, depth, f.projection);
  glm::dvec3 n = unitNormal(f.g.normals[index]);
  if (glm::dot(n, p) > 0.0) n = -n;
  const glm::dvec3 v = -p / glm::length(p);

  // 2. The budget as slices × steps; explicit counts override it.
  const int budget = s.perPixelSampleCount.empty() ? s.sampleCount : s.perPixelSampleCount[index];
  const ao::GtaoWork work = ao::gtaoWork(std::clamp(budget, 1, ao::gtaoMaxSamples));
  const int slices = s.slices > 0 ? s.slices : work.slices;
  const int steps = s.stepsPerSide > 0 ? s.stepsPerSide : work.stepsPerSide;

  // 3. The radius on screen, in pixels.
  const double radiusPx = s.radiusM * f.screenScale.x / std::abs(p.z);
  if (!(radiusPx >= 1.0)) return 1.0;

  // 4. Noise (strata centres without jitter).
  const double sliceNoise = s.jitter ? ao::gtaoSliceNoise(noisePixel, s.frameIndex) : 0.5;
  const double stepNoise = s.jitter ? ao::gtaoStepNoise(noisePixel, s.frameIndex) : 0.5;

  const glm::dvec2 centre = glm::dvec2(pixel) + 0.5;
  const glm::dvec2 size(f.g.size);
  const double radius = s.radiusM;
  double visible = 0.0, open = 0.0;
  for (int j = 0; j < slices; ++j) {
    // 5. The slice: screen direction d, tangent T ⟂ V towards +d, axis a.
    const double phi = pi * (j + sliceNoise) / slices;
    const glm::dvec2 d(std::cos(phi), std::sin(phi));
    const glm::dvec3 omega = glm::normalize(glm::dvec3(d / f.screenScale, 0.0));
    const glm::dvec3 t = glm::normalize(omega - v * glm::dot(omega, v));
    const glm::dvec3 axis = glm::cross(v, t);
    const glm::dvec3 projected = n - axis * glm::dot(n, axis);
    const double ell = glm::length(projected);
    if (!(ell > 0.0)) continue;  // N ⟂ the slice: it weighs nothing
    const double sign = glm::dot(projected, t) >= 0.0 ? 1.0 : -1.0;
    const double gamma = sign * std::acos(std::clamp(glm::dot(projected, v) / ell, -1.0, 1.0));

    // 6.–8. The horizon search on each side, as cosines from V.
    double horizon[2];
    for (int side = 0; side < 2; ++side) {
      const double dir = side == 0 ? 1.0 : -1.0;
      const double start = side == 0 ? -std::sin(gamma) : std::sin(gamma);  // tangent plane
      double h = start;
      for (int i = 0; i < steps; ++i) {
        const double u = (i + stepNoise) / steps;
        const double tPx = 1.0 + (radiusPx - 1.0) * u * u;
        const glm::dvec2 q = centre + dir * tPx * d;
        if (!(q.x >= 0.0 && q.y >= 0.0 && q.x < size.x && q.y < size.y)) break;  // off screen
        glm::dvec3 x;
        if (!samplePoint(f, q, x)) continue;  // sky
        // 7. The occluder is the slab from x to thicknessM behind it along
        // the eye ray; its horizon point is the slab's first point within the
        // radius (x itself when x is), its weight the falloff at the slab's
        // point nearest to P.
        const glm::dvec3 front = x - p;
        const double frontDistance = glm::length(front);
        if (!(frontDistance > 0.0) || !std::isfinite(frontDistance)) continue;
        const glm::dvec3 behind = x / glm::length(x);  // along the eye ray, away from the eye
        const double along = glm::dot(front, behind);
        const double nearestDepth = std::clamp(-along, 0.0, s.thicknessM);
        const double nearest = glm::length(front + nearestDepth * behind);
        const double entryDepth =
            frontDistance <= radius
                ? 0.0
                : std::clamp(-along - std::sqrt(std::max(
                                          0.0, along * along - (frontDistance * frontDistance -
                                                                radius * radius))),
                             0.0, nearestDepth);
        const glm::dvec3 toSample = front + entryDepth * behind;
        const double distance = glm::length(toSample);
        if (!(distance > 0.0)) continue;
        const double cosine = glm::dot(toSample, v) / distance;
        const double weight =
            s.falloffFraction == 0.0
                ? (nearest < radius ? 1.0 : 0.0)
                : std::clamp(((1.0 + 0.5 * s.falloffFraction) * radius - nearest) /
                                 (s.falloffFraction * radius),
                             0.0, 1.0);
        const double weighted = start + weight * (cosine - start);
        if (weighted > h)
          h = weighted;
        else
          h = std::max(start, h + s.thicknessBlend * (weighted - h));
      }
      horizon[side] = h;
    }

    // 9. The visible and the unoccluded cosine-weighted measure of the slice.
    const double thetaPlus = std::acos(std::clamp(horizon[0], -1.0, 1.0));
    const double thetaMinus = -std::acos(std::clamp(horizon[1], -1.0, 1.0));
    visible += ell * gtaoSliceVisibility(thetaMinus, thetaPlus, gamma);
    open += ell * gtaoSliceVisibility(gamma - 0.5 * pi, gamma + 0.5 * pi, gamma);
  }
  if (!(open > 0.0)) return 1.0;
  return std::clamp(visible / open, 0.0, 1.0);
}

}  // namespace

double gtaoSliceVisibility(double thetaMinus, double thetaPlus, double gamma) {
  return integrateOneSide(thetaMinus, 0.0, gamma) + integrateOneSide(0.0, thetaPlus, gamma);
}

namespace {

core::Result<Frame> makeFrame(const GBufferView& gbuffer, const glm::mat4& projectionMatrix,
                              const GtaoReferenceSettings& settings) {
  if (auto ok = checkGBufferView(gbuffer); !ok) return std::unexpected(ok.error());
  if (auto ok = checkSettings(gbuffer, settings); !ok) return std::unexpected(ok.error());
  auto projection = ao::reversedZProjection(projectionMatrix);
  if (!projection) return std::unexpected(projection.error());
  const glm::dvec2 size(gbuffer.size);
  return Frame{gbuffer, *projection, settings,
               0.5 * size * glm::dvec2(projection->xScale, projection->yScale),
               0.5 * size * (1.0 - glm::dvec2(projection->xOffset, projection->yOffset))};
}

}  // namespace

core::Result<std::vector<double>> gtaoReference(const GBufferView& gbuffer,
                                                const glm::mat4& projectionMatrix,
                                                const GtaoReferenceSettings& settings) {
  auto frame = makeFrame(gbuffer, projectionMatrix, settings);
  if (!frame) return std::unexpected(frame.error());
  std::vector<double> ao(gbuffer.depth.size(), 1.0);
  // Rows on all cores: each pixel depends on the inputs only.
  core::parallelFor(static_cast<std::size_t>(gbuffer.size.y), core::hardwareThreads(),
                    [&](std::size_t row) {
                      const int y = static_cast<int>(row);
                      for (int x = 0; x < gbuffer.size.x; ++x)
                        ao[indexOf({x, y}, gbuffer.size)] = gtaoPixel(*frame, {x, y}, {x, y});
                    });
  return ao;
}

core::Result<std::vector<double>> gtaoReferenceAt(const GBufferView& gbuffer,
                                                  const glm::mat4& projection,
                                                  const GtaoReferenceSettings& settings,
                                                  std::span<const GtaoSampleAt> samples) {
  auto frame = makeFrame(gbuffer, projection, settings);
  if (!frame) return std::unexpected(frame.error());
  std::vector<double> ao(samples.size(), 1.0);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const glm::ivec2 p = samples[i].pixel;
    if (p.x < 0 || p.y < 0 || p.x >= gbuffer.size.x || p.y >= gbuffer.size.y)
      return core::fail("GTAO reference: sample ", i, " stands for pixel (", p.x, ", ", p.y,
                        "), outside the ", gbuffer.size.x, "x", gbuffer.size.y, " G-buffer");
    ao[i] = gtaoPixel(*frame, p, samples[i].noisePixel);
  }
  return ao;
}

}  // namespace fovea::reference
