// GD-SSAO: where N(E) = Nmax it is full-frame SSAO bit for bit; everywhere it
// is the CPU reference with the per-pixel counts of the C++ sample budget.
#include "engine/passes/gd_ssao.hpp"

#include <cmath>
#include <cstring>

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
  Frame render(const test::SyntheticGBuffer& g, glm::dvec2 gazePx, const GdSsaoSettings& base) {
    Frame frame;
    auto depth =
        gpu::Texture2D::create("depth", {g.size.x, g.size.y, gpu::TextureFormat::depth32f});
    auto normals =
        gpu::Texture2D::create("normals", {g.size.x, g.size.y, gpu::TextureFormat::rg16f});
    EXPECT_TRUE(depth && normals);
    depth->upload(std::as_bytes(std::span(g.depth)));
    normals->upload(std::as_bytes(std::span(g.encodedNormals)));
    graph::RenderGraph graph(g.size);
    const graph::Texture d = graph.importTexture("depth", *depth);
    const graph::Texture n = graph.importTexture("normals", *normals);
    GdSsaoSettings settings = base;
    settings.blur = false;
    settings.mode = AoMode::full;
    const GdSsaoInputs inputs{.depth = d,
                              .normals = n,
                              .projection = g.projection,
                              .gaze = {.positionPx = gazePx},
                              .display = testDisplay()};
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
    std::vector<int> counts(frame.samples.begin(), frame.samples.end());
    reference::GtaoReferenceSettings ref;
    ref.radiusM = settings.radiusM;
    ref.falloffFraction = settings.gtao.falloffFraction;
    ref.thicknessBlend = settings.gtao.thicknessBlend;
    ref.thicknessM = settings.gtao.thicknessM;
    ref.perPixelSampleCount = counts;
    auto cpu = reference::gtaoReference(test::view(g), g.projection, ref);
    ASSERT_TRUE(cpu) << cpu.error().message;
    const test::Difference d = test::compare(frame.gaze, *cpu);
    std::printf("gaze GTAO vs CPU reference: max |diff| %.5f, mean %.2e, %.3f%% over 1/255\n",
                d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
    // As GtaoMatchesReference (tests/gpu/passes_ssao/gtao_test.cpp).
    EXPECT_LE(d.shareOver1Of255, 0.001);
    EXPECT_LE(d.mean, 1.5e-4);
  }
}

TEST_F(GdSsao, MatchesTheCpuReferenceWithPerPixelCounts) {
  for (const auto& scene : {test::boxCornerScene(), test::sphereOnFloorScene()}) {
    const auto g = test::rayCast(scene, kSize);
    const Frame frame = render(g, {40.0, 100.0}, hemisphere());
    std::vector<int> counts(frame.samples.begin(), frame.samples.end());
    auto kernel = ao::ssaoKernel(32);
    ASSERT_TRUE(kernel);
    const SsaoSettings s;
    reference::SsaoReferenceSettings ref{s.radiusM, s.biasM, s.biasDepthFactor, 32, counts};
    auto cpu = reference::ssaoReference(test::view(g), g.projection, *kernel,
                                        ao::ssaoRotationNoise(), ref);
    ASSERT_TRUE(cpu) << cpu.error().message;
    const test::Difference d = test::compare(frame.gaze, *cpu);
    std::printf("GD-SSAO vs CPU reference: max |diff| %.5f, mean %.2e, %.3f%% over 1/255\n",
                d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
    // Half-float output (1/2048 steps near 1) and float vs double arithmetic.
    EXPECT_LT(d.shareOver1Of255, 0.001);
    EXPECT_LT(d.mean, 1e-3);
  }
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
