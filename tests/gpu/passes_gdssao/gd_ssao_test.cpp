// GD-SSAO: where N(E) = Nmax it is full-frame SSAO bit for bit; everywhere it
// is the CPU reference with the per-pixel counts of the C++ sample budget.
#include "engine/passes/gd_ssao.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include <gtest/gtest.h>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/reference/gtao_reference.hpp"
#include "engine/reference/ssao_reference.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr glm::ivec2 kSize{240, 135};

// Pixels spanning 1/60° (24 x 13.5 cm at 344 cm): f_d = 30 cpd, so the white
// spot (N = 32) is a disc of ~1.4° inside a ±2° picture and N falls to ~24.
foveation::DisplayGeometry testDisplay() {
  return *foveation::DisplayGeometry::make(24.0, 13.5, 344.0, kSize, kSize);
}

struct Frame {
  std::vector<float> full, gaze;       // raw AO, GL row order
  std::vector<std::uint32_t> samples;  // GL row order
  GdSsaoOutputs gazeOutputs;
};

class GdSsao : public ::testing::Test {
 protected:
  Frame render(const test::SyntheticGBuffer& g, glm::dvec2 gazePx, const GdSsaoSettings& base,
               const foveation::DisplayGeometry& display = testDisplay()) {
    Frame frame;
    auto gbuffer = test::uploadGBuffer(g);
    if (!gbuffer) return frame;
    graph::RenderGraph graph(g.size);
    const graph::Texture d = graph.importTexture("depth", gbuffer->depth);
    const graph::Texture n = graph.importTexture("normals", gbuffer->normals);
    GdSsaoSettings settings = base;
    settings.blur = false;
    settings.mode = AoMode::full;
    const GdSsaoInputs inputs{.depth = d,
                              .normals = n,
                              .projection = g.projection,
                              .gaze = {.positionPx = gazePx},
                              .display = display};
    auto full = addGdSsaoPass(graph, shaders, inputs, settings);
    settings.mode = AoMode::gaze;
    auto gaze = addGdSsaoPass(graph, shaders, inputs, settings);
    EXPECT_TRUE(full && gaze) << (full ? gaze.error().message : full.error().message);
    if (!full || !gaze) return frame;
    graph.markOutput(full->aoRaw);
    graph.markOutput(gaze->aoRaw);
    graph.markOutput(gaze->samples);
    EXPECT_TRUE(graph.compile(executor.limits()));
    EXPECT_TRUE(graph.execute(executor));
    frame.full = graph.outputTexture(full->aoRaw).readFloats();
    frame.gaze = graph.outputTexture(gaze->aoRaw).readFloats();
    const auto bytes = graph.outputTexture(gaze->samples).readBytes();
    frame.samples.resize(bytes.size() / 4);
    std::memcpy(frame.samples.data(), bytes.data(), bytes.size());
    frame.gazeOutputs = *gaze;
    return frame;
  }

  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
};

// The paper's estimator, whatever the default.
GdSsaoSettings hemisphere() {
  GdSsaoSettings s;
  s.estimator = AoEstimator::hemisphere;
  return s;
}

// The CPU references with the GPU's per-pixel counts (GL row order).
std::vector<double> cpuHemisphere(const test::SyntheticGBuffer& g,
                                  const std::vector<std::uint32_t>& samples) {
  auto kernel = ao::ssaoKernel(32);
  EXPECT_TRUE(kernel);
  const SsaoSettings s;
  // The settings hold a span: the counts must outlive the call.
  const std::vector<int> counts(samples.begin(), samples.end());
  const reference::SsaoReferenceSettings ref{s.radiusM, s.biasM, s.biasDepthFactor, 32, counts};
  auto cpu =
      reference::ssaoReference(test::view(g), g.projection, *kernel, ao::ssaoRotationNoise(), ref);
  EXPECT_TRUE(cpu) << cpu.error().message;
  return cpu ? *cpu : std::vector<double>(g.depth.size(), -1.0);
}

std::vector<double> cpuGtao(const test::SyntheticGBuffer& g, const GdSsaoSettings& settings,
                            const std::vector<std::uint32_t>& samples) {
  reference::GtaoReferenceSettings ref;
  ref.radiusM = settings.radiusM;
  ref.falloffFraction = settings.gtao.falloffFraction;
  ref.thicknessBlend = settings.gtao.thicknessBlend;
  ref.thicknessM = settings.gtao.thicknessM;
  const std::vector<int> counts(samples.begin(), samples.end());  // outlives the span below
  ref.perPixelSampleCount = counts;
  auto cpu = reference::gtaoReference(test::view(g), g.projection, ref);
  EXPECT_TRUE(cpu) << cpu.error().message;
  return cpu ? *cpu : std::vector<double>(g.depth.size(), -1.0);
}

// GD-SSAO against its CPU reference, both estimators. R16F output (one step
// is 2^-11 = 4.9e-4 below 1) and float vs double arithmetic. Measured here
// (llvmpipe, Mesa 22.3, 3 runs) over every frame of this file:
//   hemisphere: max 4.9e-4 (one step), mean ≤ 3.0e-5;
//   GTAO:       max 9.8e-4 (two steps), none over 1/255, mean ≤ 4.0e-5.
// Bounds: hemisphere max two steps (1e-3) and mean ≤ 1e-4; GTAO at most 4
// pixels of 32,400 over 1/255 and mean ≤ 1.5e-4 (as gtao_test.cpp's).
void expectMatchesCpu(const test::Difference& d, AoEstimator estimator, double distanceCm) {
  if (estimator == AoEstimator::hemisphere) {
    EXPECT_LE(d.maxAbs, 1e-3) << distanceCm << " cm";
    EXPECT_LE(d.mean, 1e-4) << distanceCm << " cm";
  } else {
    EXPECT_LE(d.shareOver1Of255, 4.0 / (kSize.x * kSize.y)) << distanceCm << " cm";
    EXPECT_LE(d.mean, 1.5e-4) << distanceCm << " cm";
  }
}

// The C++ budget's count for GL pixel (x, yFromBottom).
int cpuCount(const foveation::SampleBudget& budget, int x, int yFromBottom) {
  return foveation::sampleCountAt(budget, x, kSize.y - 1 - yFromBottom);
}

// Full-frame and gaze-dependent raw AO of either estimator: equal bit for
// bit where N = Nmax, different somewhere outside.
void expectWhiteSpotIsFullFrame(const Frame& frame, const char* estimator) {
  ASSERT_EQ(frame.full.size(), static_cast<size_t>(kSize.x * kSize.y));
  int whiteSpot = 0, differingOutside = 0, outside = 0;
  for (int y = 0; y < kSize.y; ++y)
    for (int x = 0; x < kSize.x; ++x) {
      const size_t i = static_cast<size_t>(y * kSize.x + x);
      const int n = cpuCount(frame.gazeOutputs.budget, x, y);
      ASSERT_EQ(static_cast<int>(frame.samples[i]), n)
          << "sample map at (" << x << ", " << y << ")";
      if (n == 32) {
        ++whiteSpot;
        ASSERT_EQ(std::memcmp(&frame.full[i], &frame.gaze[i], sizeof(float)), 0)
            << "pixel (" << x << ", " << y << "): full " << frame.full[i] << ", gaze "
            << frame.gaze[i];
      } else {
        ++outside;
        differingOutside += frame.full[i] != frame.gaze[i];
      }
    }
  std::printf("%s: white spot %d px identical; outside it %d of %d px differ from full-frame\n",
              estimator, whiteSpot, differingOutside, outside);
  EXPECT_GT(whiteSpot, 1000);
  EXPECT_GT(outside, 1000);
  EXPECT_GT(differingOutside, 0) << "fewer samples must change some pixels";
}

TEST_F(GdSsao, InsideTheWhiteSpotItIsFullFrameSsaoBitForBit) {
  // A concave box corner: occlusion along the edges both inside and outside
  // the white spot, so fewer samples must show somewhere.
  const auto g = test::rayCast(test::boxCornerScene(), kSize);
  const Frame frame = render(g, {150.0, 70.0}, hemisphere());
  ASSERT_EQ(frame.full.size(), static_cast<size_t>(kSize.x * kSize.y));
  expectWhiteSpotIsFullFrame(frame, "hemisphere");
}

TEST_F(GdSsao, InsideTheWhiteSpotGazeGtaoIsFullFrameGtaoBitForBit) {
  const auto g = test::rayCast(test::boxCornerScene(), kSize);
  GdSsaoSettings settings;
  settings.estimator = AoEstimator::gtao;
  const Frame frame = render(g, {150.0, 70.0}, settings);
  ASSERT_EQ(frame.full.size(), static_cast<size_t>(kSize.x * kSize.y));
  expectWhiteSpotIsFullFrame(frame, "gtao");
}

TEST_F(GdSsao, GazeGtaoMatchesTheCpuReferenceWithPerPixelCounts) {
  for (const auto& scene : {test::boxCornerScene(), test::sphereOnFloorScene()}) {
    const auto g = test::rayCast(scene, kSize);
    GdSsaoSettings settings;
    settings.estimator = AoEstimator::gtao;
    const Frame frame = render(g, {40.0, 100.0}, settings);
    const test::Difference d = test::compare(frame.gaze, cpuGtao(g, settings, frame.samples));
    std::printf("gaze GTAO vs CPU reference: max |diff| %.5f, mean %.2e, %.3f%% over 1/255\n",
                d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
    expectMatchesCpu(d, AoEstimator::gtao, 344.0);
  }
}

TEST_F(GdSsao, MatchesTheCpuReferenceWithPerPixelCounts) {
  for (const auto& scene : {test::boxCornerScene(), test::sphereOnFloorScene()}) {
    const auto g = test::rayCast(scene, kSize);
    const Frame frame = render(g, {40.0, 100.0}, hemisphere());
    const test::Difference d = test::compare(frame.gaze, cpuHemisphere(g, frame.samples));
    std::printf("GD-SSAO vs CPU reference: max |diff| %.5f, mean %.2e, %.3f%% over 1/255\n",
                d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
    expectMatchesCpu(d, AoEstimator::hemisphere, 344.0);
  }
}

// N(E) over the paper's whole range, Nmin = 2 to Nmax = 32. One frame this
// small cannot span it: N = 2 needs fc(E) < f_d/60 and N = 13 at the gaze
// fc(0) ≈ 0.37·f_d, so fc would have to fall 22-fold across the frame, i.e. E
// reach 65°, while a frame that wide has a small f_d and N near 32
// everywhere. So the same 24 × 13.5 cm, 240 × 135 px picture is seen from
// 3.44 m (f_d = 30 cpd, N 20..32) out to 600 m (f_d = 5236 cpd, N = 2), the
// gaze in a corner, and together the frames hold every N from 2 to 32
// (checked). Each frame, both estimators, against its CPU reference with
// the GPU's counts, all on the fixture's one executor.
TEST_F(GdSsao, EveryCountFromNminToNmaxMatchesTheCpuReference) {
  const auto g = test::rayCast(test::boxCornerScene(), kSize);
  std::set<std::uint32_t> seen;
  for (double distanceCm : {344.0, 600.0, 1000.0, 1500.0, 2500.0, 4000.0, 8000.0, 2e4, 6e4}) {
    const auto display = *foveation::DisplayGeometry::make(24.0, 13.5, distanceCm, kSize, kSize);
    for (const AoEstimator estimator : {AoEstimator::hemisphere, AoEstimator::gtao}) {
      GdSsaoSettings settings;
      settings.estimator = estimator;
      const Frame frame = render(g, {0.0, 0.0}, settings, display);
      ASSERT_EQ(frame.samples.size(), g.depth.size());
      const auto [fewest, most] = std::minmax_element(frame.samples.begin(), frame.samples.end());
      seen.insert(frame.samples.begin(), frame.samples.end());
      const std::vector<double> cpu = estimator == AoEstimator::gtao
                                          ? cpuGtao(g, settings, frame.samples)
                                          : cpuHemisphere(g, frame.samples);
      const test::Difference d = test::compare(frame.gaze, cpu);
      std::printf(
          "%6.0f cm, N %2u..%2u, %-10s vs CPU: max |diff| %.5f, mean %.2e, %.3f%% over "
          "1/255\n",
          distanceCm, *fewest, *most, estimator == AoEstimator::gtao ? "gtao" : "hemisphere",
          d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
      expectMatchesCpu(d, estimator, distanceCm);
    }
  }
  for (std::uint32_t n = 2; n <= 32; ++n) EXPECT_TRUE(seen.count(n)) << "no pixel with N = " << n;
}

TEST_F(GdSsao, ModesFallbacksAndCulling) {
  const auto g = test::rayCast(test::boxOnFloorScene(), kSize);
  auto depth = gpu::Texture2D::create("depth", {kSize.x, kSize.y, gpu::TextureFormat::depth32f});
  auto normals = gpu::Texture2D::create("normals", {kSize.x, kSize.y, gpu::TextureFormat::rg16f});
  ASSERT_TRUE(depth && normals);
  graph::RenderGraph graph(kSize);
  const graph::Texture d = graph.importTexture("depth", *depth);
  const graph::Texture n = graph.importTexture("normals", *normals);
  GdSsaoSettings off;
  off.mode = AoMode::off;
  auto none = addGdSsaoPass(graph, shaders,
                            {.depth = d,
                             .normals = n,
                             .projection = g.projection,
                             .gaze = {.positionPx = {0, 0}},
                             .display = testDisplay()},
                            off);
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->ao.valid());
  EXPECT_EQ(graph.passCount(), 0u);

  GdSsaoInputs lost{.depth = d,
                    .normals = n,
                    .projection = g.projection,
                    .gaze = {.positionPx = {10, 10}},
                    .display = testDisplay()};
  lost.gaze.adjustment.fullQuality = true;
  auto full = addGdSsaoPass(graph, shaders, lost, {});
  ASSERT_TRUE(full);
  EXPECT_EQ(full->effectiveMode, AoMode::full);
  EXPECT_FALSE(full->samples.valid());

  GdSsaoInputs centred{.depth = d,
                       .normals = n,
                       .projection = g.projection,
                       .gaze = {.positionPx = {10, 10}},
                       .display = testDisplay()};
  centred.gaze.adjustment.atScreenCentre = true;
  centred.gaze.adjustment.scaleMultiplier = 3.0;
  auto wide = addGdSsaoPass(graph, shaders, centred, {});
  ASSERT_TRUE(wide);
  EXPECT_EQ(foveation::sampleCountAt(wide->budget, 120, 67), 32);
  EXPECT_NEAR(wide->budget.scale, 3.0, 1e-12);
  graph.markOutput(wide->ao);  // blurred; nobody reads the sample map or `full`
  ASSERT_TRUE(graph.compile(executor.limits()));
  std::vector<std::string> culled;
  for (const auto& c : graph.compiled().culled) culled.push_back(c.name);
  // The forced-full node's AO input, ssao and blur, and the wide node's sample map.
  EXPECT_EQ(culled.size(), 4u) << graph.dump();
  EXPECT_EQ(graph.compiled().order.size(), 3u);  // wide's AO input, ssao and blur

  GdSsaoInputs notANumber{.depth = d,
                          .normals = n,
                          .projection = g.projection,
                          .gaze = {.positionPx = {std::nan(""), 10.0}},
                          .display = testDisplay()};
  auto invalidGaze = addGdSsaoPass(graph, shaders, notANumber, {});
  ASSERT_TRUE(invalidGaze);
  EXPECT_EQ(invalidGaze->effectiveMode, AoMode::full) << "a NaN gaze is an invalid gaze";

  GdSsaoInputs bad{.depth = d,
                   .normals = n,
                   .projection = g.projection,
                   .gaze = {.positionPx = {10, 10}},
                   .display = testDisplay()};
  bad.gaze.adjustment.scaleMultiplier = 0.5;
  EXPECT_FALSE(addGdSsaoPass(graph, shaders, bad, {}));
}

// Issue 18: a gaze at NaN or +-1e30 px and a display of 0 cm never reach a
// shader. NaN: the gaze is lost (full quality). +-1e30 px: pulled in to
// foveation::kFarthestGazePx along its direction, so the budget is finite and
// the GPU's sample map is the far gaze's, checked against the model in double
// with the gaze at infinity. 0 cm: refused with the field named.
TEST_F(GdSsao, FarAndNotANumberGazesAndAZeroCmDisplayNeverReachTheShader) {
  const auto g = test::rayCast(test::boxOnFloorScene(), kSize);
  auto depth = gpu::Texture2D::create("depth", {kSize.x, kSize.y, gpu::TextureFormat::depth32f});
  auto normals = gpu::Texture2D::create("normals", {kSize.x, kSize.y, gpu::TextureFormat::rg16f});
  ASSERT_TRUE(depth && normals);
  const auto paper = foveation::DisplayGeometry::paper().withRenderSize(kSize);
  const double limitCpd = foveation::displayLimitCpd(paper);
  for (const glm::dvec2 direction : {glm::dvec2(1, 0), glm::dvec2(-1, -1)}) {
    graph::RenderGraph graph(kSize);
    const GdSsaoInputs inputs{.depth = graph.importTexture("depth", *depth),
                              .normals = graph.importTexture("normals", *normals),
                              .projection = g.projection,
                              .gaze = {.positionPx = 1e30 * direction, .valid = true},
                              .display = paper};
    auto far = addGdSsaoPass(graph, shaders, inputs, {});
    ASSERT_TRUE(far) << far.error().message;
    ASSERT_EQ(far->effectiveMode, AoMode::gaze);
    const foveation::SampleBudget& b = far->budget;
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(std::isfinite(b.gazeCm[i])) << b.gazeCm[i];
    ASSERT_TRUE(std::isfinite(b.cmPerPx.x) && std::isfinite(b.cmPerPx.y) &&
                std::isfinite(b.distanceCm));
    graph.markOutput(far->samples);
    ASSERT_TRUE(graph.compile(executor.limits()));
    ASSERT_TRUE(graph.execute(executor));
    const auto bytes = graph.outputTexture(far->samples).readBytes();
    ASSERT_EQ(bytes.size(), size_t(kSize.x * kSize.y) * 4);
    // The eye looks along (direction, 0) at infinity: E is the angle between
    // that ray and the eye->pixel ray (+y down on screen is -Y in eye space).
    const glm::dvec3 gazeRay = glm::normalize(glm::dvec3(direction.x, -direction.y, 0.0));
    int compared = 0, differ = 0, beyond90 = 0;
    for (int y = 0; y < kSize.y; ++y)
      for (int x = 0; x < kSize.x; ++x) {
        std::uint32_t gpu = 0;  // GL rows from the bottom
        std::memcpy(&gpu, &bytes[(size_t((kSize.y - 1 - y) * kSize.x + x)) * 4], 4);
        const glm::dvec3 pixelRay = paper.eyeSpacePointCm({x + 0.5, y + 0.5});
        const double e =
            std::atan2(glm::length(glm::cross(pixelRay, gazeRay)), glm::dot(pixelRay, gazeRay)) *
            180.0 / 3.14159265358979323846;
        if (std::abs(e - 90.0) < 0.1) continue;  // where the shader's "90 deg or more" begins
        const int expected = e > 90.0 ? 2 : foveation::samplesForEccentricity(e, limitCpd, {});
        beyond90 += e > 90.0;
        ++compared;
        differ += int(gpu) != expected;
      }
    std::printf(
        "gaze at 1e30 px towards (%g, %g): %d of %d px differ from the model at infinity "
        "(%d px beyond 90 deg)\n",
        direction.x, direction.y, differ, compared, beyond90);
    EXPECT_GT(compared, kSize.x * kSize.y / 2);
    EXPECT_LE(differ, compared / 100) << "the sample map is not the far gaze's";
  }

  graph::RenderGraph graph(kSize);
  GdSsaoInputs inputs{.depth = graph.importTexture("depth", *depth),
                      .normals = graph.importTexture("normals", *normals),
                      .projection = g.projection,
                      .gaze = {.positionPx = {std::nan(""), 10.0}, .valid = true},
                      .display = paper};
  auto lost = addGdSsaoPass(graph, shaders, inputs, {});
  ASSERT_TRUE(lost);
  EXPECT_EQ(lost->effectiveMode, AoMode::full) << "a NaN gaze is a lost gaze";
  EXPECT_EQ(lost->budget.maxSamples, foveation::SampleBudget{}.maxSamples);
  EXPECT_EQ(lost->budget.gazeCm, glm::vec3(0.0f)) << "no budget made from it";

  for (const auto& [field, message] :
       {std::pair{&foveation::DisplayGeometry::widthCm,
                  "GD-SSAO display: width must be a positive number of cm, found 0"},
        std::pair{&foveation::DisplayGeometry::viewingDistanceCm,
                  "GD-SSAO display: viewing distance must be a positive number of cm, found 0"}}) {
    for (const bool fallback : {false, true}) {
      inputs.gaze = {.positionPx = {100.0, 50.0}, .valid = true};
      inputs.gaze.adjustment.fullQuality = fallback;  // refused even while the gaze is lost
      inputs.display = paper;
      inputs.display.*field = 0.0;
      auto refused = addGdSsaoPass(graph, shaders, inputs, {});
      ASSERT_FALSE(refused);
      EXPECT_EQ(refused.error().message, message);
    }
  }
}

}  // namespace
}  // namespace fovea::passes
