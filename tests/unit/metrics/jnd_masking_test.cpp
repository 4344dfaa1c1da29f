// The masked JND and the JOD score against their formulas (jnd_masking.hpp,
// jod.hpp, docs/metrics.md "Masking", "The JOD score"), with every expected
// value derived here from FovVideoVDP's masking form, written out again:
//
//   threshold on a masker of amplitude m = (1 + (k·m·S)^q)^(1/p) / S
//
// flat (the unmasked 1/S) well below the knee m·S = 1/k, a straight line of
// slope q/p in log–log well above it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/reference/image_comparison.hpp"
#include "engine/reference/jnd_masking.hpp"
#include "engine/reference/jod.hpp"

namespace fovea::reference {
namespace {

// FovVideoVDP 1.2.0's released calibration (fvvdp_parameters_1_2_0.json).
constexpr double kP = 2.4, kQ = 2.43685;
const double kK = std::pow(10.0, -0.973838);

constexpr double kMeanCdM2 = 50.0;
constexpr int kW = 640, kH = 360;
foveation::DisplayGeometry display() {
  return foveation::DisplayGeometry::paper().withRenderSize({kW, kH});
}

// Barten 1999, Eq. 3.26 (as jnd_test.cpp writes it out).
double barten(double u, double L, double w) {
  const double a =
      540.0 * std::pow(1.0 + 0.7 / L, -0.2) / (1.0 + 12.0 / (w * std::pow(1.0 + u / 3.0, 2.0)));
  const double b = 0.3 * std::pow(1.0 + 100.0 / L, 0.15);
  return a * u * std::exp(-b * u) * std::sqrt(1.0 + 0.06 * std::exp(b * u));
}

// A crest of the target (x = 322 ≡ 2 mod 8) on a row where the masker
// crosses 0 (y = 180 ≡ 0 mod 4), near the centre; the gaze is on it.
const glm::dvec2 kCrest{322.5, 180.5};

// The unmasked sensitivity S of band 2 (1/8 cycle per pixel) at the gaze.
double sensitivity() {
  const auto d = display();
  const double field =
      2.0 * std::atan(d.widthCm / 2.0 / d.viewingDistanceCm) * 180.0 / std::numbers::pi;
  return barten(0.125 * d.pixelsPerDegree(kCrest), kMeanCdM2, field);
}

// Reference: a horizontal masker grating of contrast m at band 2's centre
// (varying along y). Test: the reference plus a vertical target grating of
// contrast c at the same frequency (varying along x), crest on kCrest.
struct Pair {
  std::vector<float> test, reference;
};
Pair maskedGrating(double m, double c) {
  Pair p;
  p.test.resize(kW * kH);
  p.reference.resize(kW * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double masker =
          m * std::sin(2.0 * std::numbers::pi * (y + 0.5) / 8.0 - std::numbers::pi / 8.0);
      const double target =
          c * std::sin(2.0 * std::numbers::pi * (x + 0.5) / 8.0 - std::numbers::pi / 8.0);
      p.reference[y * kW + x] = static_cast<float>(kMeanCdM2 * (1.0 + masker));
      p.test[y * kW + x] = static_cast<float>(kMeanCdM2 * (1.0 + masker + target));
    }
  return p;
}

Comparison compare(const Pair& p) {
  auto c = compareImages({kW, kH, p.test}, {kW, kH, p.reference}, display(), kCrest);
  EXPECT_TRUE(c) << c.error().message;
  return c ? *c : Comparison{};
}

float at(const std::vector<float>& map, glm::dvec2 p) {
  return map[static_cast<std::size_t>(p.y) * kW + static_cast<std::size_t>(p.x)];
}

// The hand formula's threshold contrast on a masker of m·S thresholds.
double predictedThreshold(double maskerThresholds) {
  return std::pow(1.0 + std::pow(kK * maskerThresholds, kQ), 1.0 / kP) / sensitivity();
}

// The threshold the metric measures: the masked JND is linear in the
// target's contrast c, so its threshold is c / JND(c).
double measuredThreshold(double maskerThresholds) {
  const double m = maskerThresholds / sensitivity();
  const double c = predictedThreshold(maskerThresholds);
  return c / at(compare(maskedGrating(m, c)).maskedMap, kCrest);
}

TEST(Masking, TheElevationIsTheFormulas) {
  const MaskingSettings s;
  EXPECT_NEAR(s.k, kK, 1e-9);
  EXPECT_EQ(thresholdElevation(0.0, s), 1.0);
  EXPECT_NEAR(thresholdElevation(1.0 / kK, s), std::pow(2.0, 1.0 / kP), 1e-8);
  EXPECT_NEAR(thresholdElevation(1000.0, s), std::pow(1.0 + std::pow(kK * 1000.0, kQ), 1.0 / kP),
              1e-6);
}

// One measurement per masker level (each is a 640 × 360 comparison).
TEST(Masking, AGratingsThresholdFollowsTheElevationCurveFlatBelowTheKneeSlopeQOverPAbove) {
  ASSERT_LT(200.0 / sensitivity(), 0.6) << "the masker must keep the luminance positive";
  const double levels[] = {0.3, 1.0, 10.0, 50.0, 200.0};  // m·S, the knee at 1/k ≈ 9.4
  double measured[5];
  for (int i = 0; i < 5; ++i) {
    measured[i] = measuredThreshold(levels[i]);
    EXPECT_NEAR(measured[i] / predictedThreshold(levels[i]), 1.0, 0.05) << "m·S = " << levels[i];
  }
  // Flat below the knee: the unmasked threshold 1/S (the formula: ×1.0004 at m·S = 1).
  const double unmasked = 1.0 / sensitivity();
  EXPECT_NEAR(measured[0] / unmasked, 1.0, 0.05);
  EXPECT_NEAR(measured[1] / unmasked, 1.0, 0.05);
  // Well above it, a log–log slope of q/p ≈ 1.015 (50 → 200 thresholds: the
  // formula's own slope there, 1.010, is q/p within 0.5 %).
  const double slope = std::log(measured[4] / measured[3]) / std::log(levels[4] / levels[3]);
  EXPECT_NEAR(slope / (kQ / kP), 1.0, 0.05);
  EXPECT_GT(measured[2] / unmasked, 1.2) << "at the knee the masker already raises it";
}

TEST(Masking, WithoutAMaskerTheMaskedMapIsTheStrictOne) {
  const double c = 1.0 / sensitivity();
  const Comparison r = compare(maskedGrating(0.0, c));
  ASSERT_EQ(r.maskedMap.size(), r.strictMap.size());
  EXPECT_NEAR(at(r.maskedMap, kCrest), at(r.strictMap, kCrest), 1e-3 * at(r.strictMap, kCrest));
  EXPECT_NEAR(at(r.strictMap, kCrest), 1.0, 0.1);  // the grating is at threshold
}

TEST(Masking, TheMaskedMapNeverExceedsTheStrictOne) {
  const Comparison r = compare(maskedGrating(30.0 / sensitivity(), 3.0 / sensitivity()));
  for (std::size_t i = 0; i < r.maskedMap.size(); ++i)
    ASSERT_LE(r.maskedMap[i], r.strictMap[i] * (1.0f + 1e-5f) + 1e-7f) << i;
  EXPECT_LT(r.masked.all.p99, 0.5 * r.strict.all.p99) << "30 thresholds of masker: e ≈ 3";
}

TEST(Jod, IdenticalImagesScoreExactlyTenWithZeroJnd) {
  const Pair p = maskedGrating(0.1, 0.0);
  auto r = compareImages({kW, kH, p.reference}, {kW, kH, p.reference}, display(), kCrest);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->jod, 10.0);
  EXPECT_EQ(r->masked.all.max, 0.0);
  EXPECT_EQ(r->strict.all.max, 0.0);
}

TEST(Jod, PoolingAndMappingAreTheFormulas) {
  // A constant d = 2 in band 1 only: Q_1 = (mean (2^p)^β)^(1/β) = 2^p.
  BandContrasts bands;
  bands.size = {4, 1};
  for (auto& b : bands.contrast) b.assign(4, 0.0f);
  bands.contrast[1].assign(4, 2.0f);
  const auto pooled = pooledBandDifferences(bands, 2.4, 1.5);
  EXPECT_NEAR(pooled[1], std::pow(2.0, 2.4), 1e-9);
  EXPECT_EQ(pooled[0], 0.0);
  // Half the pixels at d = 1: (½·1)^(1/β) with β = 2 → √½.
  bands.contrast[1] = {1.0f, 1.0f, 0.0f, 0.0f};
  EXPECT_NEAR(pooledBandDifferences(bands, 2.4, 2.0)[1], std::sqrt(0.5), 1e-9);

  // w: 1 at 1 cpd, 3 at 2 cpd (nodes 2 and 3), so 2 at √2 cpd (halfway in
  // log₂ f), 3 beyond 32 cpd's neighbours only where set.
  JodSettings s;
  s.exponent = 0.6;
  s.weightAtCpd = {0.0, 0.0, 1.0, 3.0, 0.0, 0.0, 0.0, 5.0};
  EXPECT_NEAR(s.weight(std::sqrt(2.0)), 2.0, 1e-12);
  EXPECT_NEAR(s.weight(0.1), 0.0, 1e-12);    // below the first node: its value
  EXPECT_NEAR(s.weight(100.0), 5.0, 1e-12);  // beyond the last: its value
  std::array<double, kJndBands> q{}, cpd{};
  cpd = {32.0, 16.0, 8.0, 4.0, 2.0, 1.0, std::sqrt(2.0)};
  q[4] = 1.5;  // at 2 cpd, w = 3
  q[6] = 2.0;  // at √2 cpd, w = 2
  q[0] = 0.1;  // at 32 cpd, w = 5
  EXPECT_NEAR(jodFromPooled(q, cpd, s), 10.0 - std::pow(3.0 * 1.5 + 2.0 * 2.0 + 5.0 * 0.1, 0.6),
              1e-12);
  EXPECT_EQ(jodFromPooled({}, cpd, s), 10.0);
}

}  // namespace
}  // namespace fovea::reference
