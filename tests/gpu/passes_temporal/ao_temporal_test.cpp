// Temporal accumulation of AO (issue 16, item 2) on synthetic G-buffers,
// against the CPU reference (engine/reference/ao_temporal_reference.cpp):
// a static camera, a camera translation (history found at the moved
// pixel), depth discontinuities and a moved object (rejected), a 20° gaze
// jump (the new fovea is this frame's input bit for bit), N == cap (never
// accumulates), reset / size / projection changes, a 1 × 1 target, many
// frames (the count clamps, no drift, values in [0, 1]) and a finer
// multi-rate tile (a budget rise).
//
// The AO inputs are synthetic patterns of multiples of 1/1024 (exact in
// R16F), not an estimator's: the pass is estimator-agnostic. Tolerance: the
// output is R16F (a step is 2^-11 ≈ 4.9e-4 just below 1, and llvmpipe's
// conversion was measured to err by up to one step, 4.88e-4), the GPU
// blends in fp32, the reference in double: 6e-4. The GPU and the reference
// may decide a rejection differently only where a test lands within float
// rounding of its threshold or of a texel edge; at most 0.5 % of the pixels
// (none were seen in these scenes).
#include "engine/passes/ao_temporal.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <span>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/foveation/ao_rate_tiles.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/ao_input.hpp"
#include "engine/reference/ao_temporal_reference.hpp"
#include "engine/reference/ssao_reference.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr glm::ivec2 kSize{64, 48};
constexpr double kTolerance = 6e-4;

struct TemporalFrame {
  test::SyntheticGBuffer g;
  glm::mat4 view{1.0f};
  std::vector<float> ao;  // GL rows
  std::optional<foveation::SampleBudget> budget;
  int sampleCount = 4;
  std::optional<foveation::AoRateTiles> tiles;
};

struct Output {
  std::vector<float> ao, weight;
};

glm::mat4 viewOf(const test::SyntheticScene& s) {
  return glm::mat4(glm::lookAt(s.eye, s.target, glm::dvec3(0, 1, 0)));
}

// A pattern of multiples of 1/1024 in [0.5, 1), different each `seed`.
std::vector<float> pattern(glm::ivec2 size, int seed) {
  std::vector<float> ao(static_cast<std::size_t>(size.x * size.y));
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x)
      ao[static_cast<std::size_t>(y * size.x + x)] =
          static_cast<float>(512 + (x * 37 + y * 91 + seed * 211) % 512) / 1024.0f;
  return ao;
}

TemporalFrame frame(const test::SyntheticScene& scene, glm::ivec2 size, int seed) {
  return {test::rayCast(scene, size),
          viewOf(scene),
          pattern(size, seed),
          std::nullopt,
          4,
          std::nullopt};
}

// n per pixel (GL rows) as the pass takes it.
std::vector<int> counts(const TemporalFrame& f) {
  const glm::ivec2 size = f.g.size;
  std::vector<int> n(static_cast<std::size_t>(size.x * size.y), f.sampleCount);
  if (f.budget)
    for (int y = 0; y < size.y; ++y)
      for (int x = 0; x < size.x; ++x)
        n[static_cast<std::size_t>(y * size.x + x)] =
            std::max(1, foveation::sampleCountAt(*f.budget, x, size.y - 1 - y));
  return n;
}

std::vector<int> rates(const TemporalFrame& f) {
  if (!f.tiles) return {};
  const glm::ivec2 size = f.g.size;
  std::vector<int> r(static_cast<std::size_t>(size.x * size.y));
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x)
      r[static_cast<std::size_t>(y * size.x + x)] = f.tiles->rateAtPixel(x, size.y - 1 - y);
  return r;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

class AoTemporal : public ::testing::Test {
 protected:
  // One frame through the AO input and the temporal pass; the reference
  // advances alongside.
  Output render(const TemporalFrame& f, AoHistory& history, const AoTemporalSettings& s) {
    Output out;
    auto gbuffer = test::uploadGBuffer(f.g);
    auto ao = gpu::Texture2D::create("test ao", {f.g.size.x, f.g.size.y, gpu::TextureFormat::r16f});
    if (!gbuffer || !ao) {
      ADD_FAILURE() << "cannot create the input textures";
      return out;
    }
    ao->upload(std::as_bytes(std::span(f.ao)));
    std::optional<gpu::Texture2D> tiles;
    graph::RenderGraph graph(f.g.size);
    AoTemporalInputs inputs;
    inputs.ao = graph.importTexture("ao", *ao);
    auto aoInput =
        addAoInputPass(graph, shaders,
                       {graph.importTexture("depth", gbuffer->depth),
                        graph.importTexture("normals", gbuffer->normals), f.g.projection});
    if (!aoInput) {
      ADD_FAILURE() << aoInput.error().message;
      return out;
    }
    inputs.aoInput = *aoInput;
    inputs.projection = f.g.projection;
    inputs.view = f.view;
    inputs.budget = f.budget;
    inputs.sampleCount = f.sampleCount;
    inputs.fullQualitySamples = fullQuality;
    if (f.tiles) {
      const std::vector<std::uint32_t> codes = foveation::aoRateTileCodes(*f.tiles);
      auto t = gpu::Texture2D::create(
          "test tiles", {f.tiles->tileCount.x, f.tiles->tileCount.y, gpu::TextureFormat::r32ui});
      if (!t) {
        ADD_FAILURE() << t.error().message;
        return out;
      }
      // Rows top first in the codes; the texture's rows are the tiles' rows
      // (ao_rate_tiles.glsl indexes them from the top).
      t->upload(std::as_bytes(std::span(codes)));
      tiles = std::move(*t);
      inputs.rateTiles = graph.importTexture("tiles", *tiles);
      inputs.rateTileSizePx = f.tiles->tileSizePx;
    }
    auto temporal = addAoTemporalPass(graph, shaders, inputs, s, history);
    if (!temporal) {
      ADD_FAILURE() << temporal.error().message;
      return out;
    }
    graph.markOutput(temporal->ao);
    graph.markOutput(temporal->weight);
    auto compiled = graph.compile(executor.limits());
    EXPECT_TRUE(compiled) << (compiled ? "" : compiled.error().message);
    auto executed = graph.execute(executor);
    EXPECT_TRUE(executed) << (executed ? "" : executed.error().message);
    if (!compiled || !executed) return out;
    out.ao = graph.outputTexture(temporal->ao).readFloats();
    out.weight = graph.outputTexture(temporal->weight).readFloats();
    return out;
  }

  reference::AoTemporalReferenceResult cpu(const TemporalFrame& f, int cap,
                                           const AoTemporalSettings& s) {
    const std::vector<double> ao(f.ao.begin(), f.ao.end());
    const std::vector<int> n = counts(f), r = rates(f);
    reference::AoTemporalReferenceFrame in{test::view(f.g), f.g.projection, f.view, ao, n, r};
    auto result =
        reference::aoTemporalReference(in,
                                       {cap, static_cast<double>(s.depthTolerance),
                                        static_cast<double>(s.normalCosMin), 1, fullQuality},
                                       state);
    EXPECT_TRUE(result) << (result ? "" : result.error().message);
    return result ? *result : reference::AoTemporalReferenceResult{};
  }

  // The GPU's output against the reference's: within kTolerance, and bit
  // for bit this frame's input wherever the reference keeps no history;
  // returns how many pixels accumulated.
  int expectMatches(const Output& gpu, const reference::AoTemporalReferenceResult& ref,
                    const TemporalFrame& f, const char* what) {
    EXPECT_EQ(gpu.ao.size(), ref.ao.size()) << what;
    if (gpu.ao.size() != ref.ao.size()) return 0;
    int off = 0, copiesDiffer = 0, accumulated = 0;
    double maxDiff = 0.0;
    for (std::size_t i = 0; i < gpu.ao.size(); ++i) {
      const double d = std::abs(static_cast<double>(gpu.ao[i]) - ref.ao[i]);
      EXPECT_TRUE(std::isfinite(gpu.ao[i]) && std::isfinite(gpu.weight[i])) << what << " " << i;
      EXPECT_TRUE(gpu.ao[i] >= 0.0f && gpu.ao[i] <= 1.0f) << what << " " << i;
      EXPECT_TRUE(gpu.weight[i] >= 0.0f && gpu.weight[i] <= 1.0f) << what << " " << i;
      maxDiff = std::max(maxDiff, d);
      off += d > kTolerance;
      if (ref.weight[i] == 0.0)
        copiesDiffer += !sameBits(gpu.ao[i], f.ao[i]);
      else
        ++accumulated;
    }
    const int allowed = static_cast<int>(gpu.ao.size() / 200);
    std::printf(
        "%-28s accumulated %5d of %5zu px; max |gpu-cpu| %.2e; off %d; copies differing %d\n", what,
        accumulated, gpu.ao.size(), maxDiff, off, copiesDiffer);
    EXPECT_LE(off, allowed) << what;
    EXPECT_LE(copiesDiffer, allowed) << what;
    return accumulated;
  }

  static void expectInputBitForBit(const Output& gpu, const TemporalFrame& f, const char* what) {
    ASSERT_EQ(gpu.ao.size(), f.ao.size()) << what;
    for (std::size_t i = 0; i < gpu.ao.size(); ++i)
      ASSERT_TRUE(sameBits(gpu.ao[i], f.ao[i]))
          << what << ": pixel " << i << " " << gpu.ao[i] << " vs input " << f.ao[i];
  }

  AoTemporalSettings enabled(int cap = 32) {
    AoTemporalSettings s;
    s.enabled = true;
    s.historySamples = cap;
    return s;
  }

  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
  reference::AoTemporalReferenceState state;
  int fullQuality = 0;  // AoTemporalInputs::fullQualitySamples of the frames rendered
};

TEST_F(AoTemporal, AtFullQualitySamplesNothingAccumulatesUnderALargerCap) {
  // n = 4 everywhere, cap 32: with full quality at 4 (the gaze modes' white
  // spot at N = Nmax) every frame is its input; at 8 the pixels accumulate.
  for (int quality : {4, 8}) {
    fullQuality = quality;
    state = {};
    AoHistory history;
    const AoTemporalSettings s = enabled(32);
    int accumulated = 0;
    for (int k = 1; k <= 3; ++k) {
      const TemporalFrame f = frame(test::boxOnFloorScene(), kSize, k);
      const Output o = render(f, history, s);
      accumulated =
          expectMatches(o, cpu(f, 32, s), f, quality == 4 ? "full quality 4" : "full quality 8");
      if (quality == 4) expectInputBitForBit(o, f, "full quality 4");
    }
    if (quality == 4) {
      EXPECT_EQ(accumulated, 0);
    } else {
      EXPECT_GT(accumulated, kSize.x * kSize.y / 2);
    }
  }
}

TEST_F(AoTemporal, StaticCameraTwoFramesMatchTheReference) {
  AoHistory history;
  const AoTemporalSettings s = enabled();
  const TemporalFrame f1 = frame(test::boxOnFloorScene(), kSize, 1);
  const Output o1 = render(f1, history, s);
  expectInputBitForBit(o1, f1, "first frame");
  expectMatches(o1, cpu(f1, 32, s), f1, "first frame");
  const TemporalFrame f2 = frame(test::boxOnFloorScene(), kSize, 2);
  const Output o2 = render(f2, history, s);
  const int accumulated = expectMatches(o2, cpu(f2, 32, s), f2, "static, second frame");
  int surface = 0;
  for (float z : f2.g.depth) surface += z > 0.0f;
  EXPECT_EQ(accumulated, surface) << "every surface pixel keeps its history";
  // n = 4 twice: an even mix, weight 8 / 32.
  for (std::size_t i = 0; i < o2.ao.size(); ++i)
    if (f2.g.depth[i] > 0.0f) {
      ASSERT_NEAR(o2.ao[i], 0.5 * (f1.ao[i] + f2.ao[i]), kTolerance) << i;
      ASSERT_EQ(o2.weight[i], 0.25f) << i;
    }
}

TEST_F(AoTemporal, CameraTranslationFindsThePlanesHistoryAtTheMovedPixel) {
  // A wall seen head-on from 4 m; the camera moves right by 3 pixels' worth
  // at the wall, so frame 2's pixel x sees what frame 1's pixel x + 3 saw.
  test::SyntheticScene scene;
  scene.eye = {0.0, 0.0, 4.0};
  scene.target = {0.0, 0.0, 0.0};
  scene.planes = {{{0, 0, 0}, {0, 0, 1}}};
  AoHistory history;
  const AoTemporalSettings s = enabled();
  const TemporalFrame f1 = frame(scene, kSize, 1);
  render(f1, history, s);
  cpu(f1, 32, s);
  const double pxPerM = f1.g.projection[0][0] * kSize.x / 2.0 / 4.0;
  const double dx = 3.0 / pxPerM;
  scene.eye.x += dx;
  scene.target.x += dx;
  const TemporalFrame f2 = frame(scene, kSize, 2);
  const Output o2 = render(f2, history, s);
  expectMatches(o2, cpu(f2, 32, s), f2, "translated camera");
  ASSERT_EQ(o2.ao.size(), f2.ao.size());
  for (int y = 0; y < kSize.y; ++y)
    for (int x = 0; x < kSize.x; ++x) {
      const auto i = static_cast<std::size_t>(y * kSize.x + x);
      if (x + 3 < kSize.x) {
        ASSERT_NEAR(o2.ao[i], 0.5 * (f1.ao[i + 3] + f2.ao[i]), kTolerance) << x << ", " << y;
      } else {  // last frame saw this off-screen
        ASSERT_TRUE(sameBits(o2.ao[i], f2.ao[i])) << x << ", " << y;
      }
    }
}

TEST_F(AoTemporal, DepthDiscontinuitiesAndAMovedObjectReject) {
  // The camera slides sideways past the box: the floor it uncovers has no
  // history of its own (last frame saw the box there).
  test::SyntheticScene scene = test::boxOnFloorScene();
  AoHistory history;
  const AoTemporalSettings s = enabled();
  const TemporalFrame f1 = frame(scene, kSize, 1);
  render(f1, history, s);
  cpu(f1, 32, s);
  scene.eye.x += 0.4;
  scene.target.x += 0.4;
  const TemporalFrame f2 = frame(scene, kSize, 2);
  const Output o2 = render(f2, history, s);
  const auto ref2 = cpu(f2, 32, s);
  expectMatches(o2, ref2, f2, "camera past a box");
  int rejected = 0;
  for (std::size_t i = 0; i < ref2.weight.size(); ++i)
    rejected += f2.g.depth[i] > 0.0f && ref2.weight[i] == 0.0;
  std::printf("  %d surface pixels rejected (disocclusion, off-screen)\n", rejected);
  EXPECT_GT(rejected, 20);

  // An animated object (no motion vectors): the box moves, the camera does
  // not; where it was and where it is now the depth test rejects.
  scene.boxes[0].min.x += 0.3;
  scene.boxes[0].max.x += 0.3;
  const TemporalFrame f3 = frame(scene, kSize, 3);
  const Output o3 = render(f3, history, s);
  const auto ref3 = cpu(f3, 32, s);
  expectMatches(o3, ref3, f3, "moved box");
  int moved = 0;
  for (std::size_t i = 0; i < ref3.weight.size(); ++i)
    if (f3.g.depth[i] > 0.0f && f2.g.depth[i] > 0.0f &&
        std::abs(f3.g.depth[i] - f2.g.depth[i]) > 0.05f * f2.g.depth[i]) {
      ++moved;
      EXPECT_EQ(ref3.weight[i], 0.0) << i;
    }
  EXPECT_GT(moved, 20);
}

TEST_F(AoTemporal, TheNewFoveaAfterATwentyDegreeGazeJumpIsThisFramesInput) {
  // The paper's display rendered at 64 × 36 with f_d of its native grid, so
  // the white spot is a few pixels and N falls to ~10 at 20°.
  const glm::ivec2 size{64, 36};
  const foveation::DisplayGeometry display =
      foveation::DisplayGeometry::paper().withRenderSize(size);
  foveation::FoveationSettings fs;
  fs.limitGrid = foveation::PixelGrid::native;
  // Gaze 1 at 15° left of the centre, gaze 2 20° to its right.
  const double cmPerPx = display.widthCm / size.x;
  const double d = display.viewingDistanceCm;
  const double x1 = -d * std::tan(15.0 * M_PI / 180.0), x2 = d * std::tan(5.0 * M_PI / 180.0);
  const glm::dvec2 gaze1(size.x / 2.0 + x1 / cmPerPx, 18.0),
      gaze2(size.x / 2.0 + x2 / cmPerPx, 18.0);
  AoHistory history;
  const AoTemporalSettings s = enabled(0);  // cap = Nmax = 32
  std::vector<int> lastN;
  for (int k = 1; k <= 4; ++k) {
    TemporalFrame f = frame(test::boxCornerScene(), size, k);
    f.budget = foveation::makeSampleBudget(display, k < 4 ? gaze1 : gaze2, fs);
    const Output o = render(f, history, s);
    const auto ref = cpu(f, 32, s);
    expectMatches(o, ref, f, k < 4 ? "fixation" : "after the 20 deg jump");
    const std::vector<int> n = counts(f);
    if (k == 4) {
      ASSERT_EQ(o.ao.size(), n.size());
      int newFovea = 0, rose = 0, accumulated = 0;
      for (std::size_t i = 0; i < n.size(); ++i) {
        if (n[i] > lastN[i]) {
          ++rose;
          ASSERT_TRUE(sameBits(o.ao[i], f.ao[i]))
              << "pixel " << i << ": N " << lastN[i] << " -> " << n[i];
          newFovea += n[i] == 32;
        }
        accumulated += ref.weight[i] > 0.0;
      }
      std::printf(
          "  after the jump: %d px rose (%d now N = 32) and took this frame's AO; %d "
          "accumulated\n",
          rose, newFovea, accumulated);
      EXPECT_GE(newFovea, 4);
      EXPECT_GT(accumulated, 100) << "where N fell or stayed, the periphery accumulates";
    }
    lastN = n;
  }
}

// A lost gaze falls back to full quality (uniform Nmax, as GD-SSAO does):
// every pixel's budget rose, so the first full frame is its input exactly.
TEST_F(AoTemporal, AGazeLostToFullQualityDropsTheHistoryEverywhere) {
  const glm::ivec2 size{64, 36};
  const foveation::DisplayGeometry display =
      foveation::DisplayGeometry::paper().withRenderSize(size);
  foveation::FoveationSettings fs;
  fs.limitGrid = foveation::PixelGrid::native;
  AoHistory history;
  const AoTemporalSettings s = enabled(0);
  for (int k = 1; k <= 2; ++k) {
    TemporalFrame f = frame(test::boxCornerScene(), size, k);
    f.budget = foveation::makeSampleBudget(display, {32.0, 18.0}, fs);
    render(f, history, s);
  }
  TemporalFrame lost = frame(test::boxCornerScene(), size, 3);
  lost.sampleCount = 32;
  expectInputBitForBit(render(lost, history, s), lost, "gaze lost: full quality");
}

TEST_F(AoTemporal, WhereNIsTheCapThereIsNeverAccumulation) {
  AoHistory history;
  const AoTemporalSettings s = enabled(0);  // cap = Nmax = sampleCount = 32
  for (int k = 1; k <= 3; ++k) {
    TemporalFrame f = frame(test::boxCornerScene(), kSize, k);
    f.sampleCount = 32;
    const Output o = render(f, history, s);
    expectInputBitForBit(o, f, "full mode");
    for (float w : o.weight) ASSERT_EQ(w, 1.0f);
  }
}

TEST_F(AoTemporal, ResetSizeAndProjectionChangesDropTheHistory) {
  AoHistory history;
  const AoTemporalSettings s = enabled();
  render(frame(test::boxCornerScene(), kSize, 1), history, s);
  const TemporalFrame f2 = frame(test::boxCornerScene(), kSize, 2);
  const Output o2 = render(f2, history, s);
  ASSERT_FALSE(o2.ao.empty());
  EXPECT_NE(std::memcmp(o2.ao.data(), f2.ao.data(), o2.ao.size() * sizeof(float)), 0);
  EXPECT_EQ(history.frameIndex(), 2u);

  history.reset();  // camera cut
  const TemporalFrame f3 = frame(test::boxCornerScene(), kSize, 3);
  expectInputBitForBit(render(f3, history, s), f3, "after reset()");

  const TemporalFrame f4 = frame(test::boxCornerScene(), {48, 40}, 4);
  expectInputBitForBit(render(f4, history, s), f4, "new size");
  EXPECT_EQ(history.size(), glm::ivec2(48, 40));

  test::SyntheticScene wider = test::boxCornerScene();
  wider.verticalFovRad = 1.2;
  const TemporalFrame f5 = frame(wider, {48, 40}, 5);
  expectInputBitForBit(render(f5, history, s), f5, "new projection");
  // And the next frame accumulates again.
  const TemporalFrame f6 = frame(wider, {48, 40}, 6);
  const Output o6 = render(f6, history, s);
  ASSERT_FALSE(o6.ao.empty());
  EXPECT_NE(std::memcmp(o6.ao.data(), f6.ao.data(), o6.ao.size() * sizeof(float)), 0);
}

TEST_F(AoTemporal, OneByOneTarget) {
  test::SyntheticScene scene;
  scene.eye = {0.0, 0.0, 2.0};
  scene.planes = {{{0, 0, 0}, {0, 0, 1}}};
  AoHistory history;
  const AoTemporalSettings s = enabled();
  for (int k = 1; k <= 3; ++k) {
    const TemporalFrame f = frame(scene, {1, 1}, k);
    const Output o = render(f, history, s);
    ASSERT_EQ(o.ao.size(), 1u);
    expectMatches(o, cpu(f, 32, s), f, "1 x 1");
  }
}

TEST_F(AoTemporal, ManyFramesClampTheCountConvergeAndStayInRange) {
  AoHistory history;
  const AoTemporalSettings s = enabled();
  const test::SyntheticScene scene = test::sphereOnFloorScene();
  // A constant input stays that value exactly (no drift) while the weight
  // climbs to the cap, 4 samples a frame.
  for (int k = 1; k <= 12; ++k) {
    TemporalFrame f = frame(scene, kSize, 0);
    std::fill(f.ao.begin(), f.ao.end(), 0.75f);
    const Output o = render(f, history, s);
    cpu(f, 32, s);
    ASSERT_EQ(o.ao.size(), f.ao.size());
    for (std::size_t i = 0; i < o.ao.size(); ++i) {
      ASSERT_EQ(o.ao[i], 0.75f) << "frame " << k << " pixel " << i;
      if (f.g.depth[i] > 0.0f) {
        ASSERT_EQ(o.weight[i], std::min(1.0f, 4.0f * static_cast<float>(k) / 32.0f)) << k;
      }
    }
  }
  // Then inputs over the whole [0, 1]: each frame the reference's, in range.
  for (int k = 0; k < 24; ++k) {
    TemporalFrame f = frame(scene, kSize, k);
    for (std::size_t i = 0; i < f.ao.size(); ++i)
      f.ao[i] = static_cast<float>((i * 389 + static_cast<std::size_t>(k) * 701) % 1025) / 1024.0f;
    const Output o = render(f, history, s);
    expectMatches(o, cpu(f, 32, s), f, "varying input");
  }
}

TEST_F(AoTemporal, AFinerRateTileIsABudgetRise) {
  // Multi-rate: every tile half rate, then the top-left tile full rate (and
  // no other: a flipped row order would put it bottom-left).
  AoHistory history;
  const AoTemporalSettings s = enabled();
  TemporalFrame f1 = frame(test::boxCornerScene(), kSize, 1);
  f1.tiles = foveation::uniformAoRateTiles(kSize, 2, 16);
  render(f1, history, s);
  cpu(f1, 32, s);
  TemporalFrame f2 = frame(test::boxCornerScene(), kSize, 2);
  foveation::AoRateTiles finer = foveation::uniformAoRateTiles(kSize, 2, 16);
  finer.rates.at(0) = 1;  // rows top first
  f2.tiles = std::move(finer);
  const Output o2 = render(f2, history, s);
  const auto ref = cpu(f2, 32, s);
  expectMatches(o2, ref, f2, "finer tiles");
  int finerPixels = 0, accumulated = 0;
  for (int y = 0; y < kSize.y; ++y)
    for (int x = 0; x < kSize.x; ++x) {
      const auto i = static_cast<std::size_t>(y * kSize.x + x);
      if (x < 16 && y >= kSize.y - 16) {  // GL rows: the top tile row
        ++finerPixels;
        ASSERT_TRUE(sameBits(o2.ao[i], f2.ao[i])) << x << ", " << y;
      } else {
        accumulated += ref.weight[i] > 0.0;
      }
    }
  EXPECT_EQ(finerPixels, 16 * 16);
  EXPECT_GT(accumulated, 2000) << "the other tiles, bottom-left among them, accumulate";
}

// frameSampleDivisor: "ao reproject" before SSAO; where the history holds
// h >= cap - n the SSAO variant takes ceil(n / d) samples. Static camera, n
// = 8 of a 32-sample kernel, cap 32, d = 4: frames 1-3 take 8 samples
// (h = 0, 8, 16), from frame 4 on 2 (h >= 24), and the count still clamps at
// the cap. The raw SSAO is checked against the CPU SSAO with the reference's
// counts, the accumulation against the reference fed the GPU's raw AO.
TEST_F(AoTemporal, FrameSampleDivisorTakesFewerSamplesWhereTheHistoryMakesUpTheRest) {
  AoHistory history;
  AoTemporalSettings s = enabled(32);
  s.frameSampleDivisor = 4;
  const test::SyntheticGBuffer g = test::rayCast(test::boxCornerScene(), kSize);
  auto gbuffer = test::uploadGBuffer(g);
  ASSERT_TRUE(gbuffer);
  int surface = 0;
  for (float z : g.depth) surface += z > 0.0f;
  for (int k = 1; k <= 10; ++k) {
    graph::RenderGraph graph(kSize);
    auto aoInput = addAoInputPass(graph, shaders,
                                  {graph.importTexture("depth", gbuffer->depth),
                                   graph.importTexture("normals", gbuffer->normals), g.projection});
    ASSERT_TRUE(aoInput);
    AoTemporalInputs inputs;
    inputs.aoInput = *aoInput;
    inputs.projection = g.projection;
    inputs.view = viewOf(test::boxCornerScene());
    inputs.sampleCount = 8;
    auto count = addAoReprojectPass(graph, shaders, inputs, s, history);
    ASSERT_TRUE(count) << count.error().message;
    SsaoSettings ssaoSettings;
    ssaoSettings.sampleCount = 8;
    ssaoSettings.frameIndex = history.frameIndex();
    auto ssao =
        addSsaoPass(graph, shaders, {*aoInput, g.projection, aoFrameReduction(*count, inputs, s)},
                    ssaoSettings);
    ASSERT_TRUE(ssao) << ssao.error().message;
    inputs.ao = ssao->ao;
    inputs.historyCount = *count;
    auto temporal = addAoTemporalPass(graph, shaders, inputs, s, history);
    ASSERT_TRUE(temporal) << temporal.error().message;
    graph.markOutput(ssao->ao);
    graph.markOutput(temporal->ao);
    graph.markOutput(temporal->weight);
    ASSERT_TRUE(graph.compile(executor.limits()));
    ASSERT_TRUE(graph.execute(executor));
    TemporalFrame f{g, inputs.view, graph.outputTexture(ssao->ao).readFloats(), std::nullopt,
                    8, std::nullopt};
    const Output o{graph.outputTexture(temporal->ao).readFloats(),
                   graph.outputTexture(temporal->weight).readFloats()};

    reference::AoTemporalReferenceSettings rs{32, s.depthTolerance, s.normalCosMin, 4};
    const std::vector<int> n = counts(f);
    const reference::AoTemporalReferenceFrame in{test::view(g), g.projection, f.view, {}, n, {}};
    auto used = reference::aoTemporalReferenceFrameSamples(in, rs, state);
    ASSERT_TRUE(used) << used.error().message;
    int reduced = 0;
    for (std::size_t i = 0; i < used->size(); ++i) reduced += (*used)[i] == 2;
    EXPECT_EQ(reduced, k < 4 ? 0 : surface) << "frame " << k;
    // The raw SSAO took the reference's counts.
    reference::SsaoReferenceSettings ssaoRef = test::referenceSettings(ssaoSettings);
    ssaoRef.perPixelSampleCount = *used;
    auto cpuSsao = reference::ssaoReference(test::view(g), g.projection, *ao::ssaoKernel(32),
                                            ao::ssaoRotationNoise(), ssaoRef);
    ASSERT_TRUE(cpuSsao);
    const test::Difference d = test::compare(f.ao, *cpuSsao);
    EXPECT_LE(d.shareOver1Of255, 4.0 / (kSize.x * kSize.y)) << "frame " << k;
    // The accumulation weights the frame by those counts.
    const std::vector<double> raw(f.ao.begin(), f.ao.end());
    const reference::AoTemporalReferenceFrame withAo{
        test::view(g), g.projection, f.view, raw, n, {}};
    auto ref = reference::aoTemporalReference(withAo, rs, state);
    ASSERT_TRUE(ref) << ref.error().message;
    expectMatches(o, *ref, f, k < 4 ? "divisor 4, full frames" : "divisor 4, reduced frames");
    for (std::size_t i = 0; i < ref->count.size(); ++i) ASSERT_LE(ref->count[i], 32.0);
  }
}

// Why the SSAO rotates per frame: with a static camera and 4 of 32 kernel
// samples a frame, 8 rotated frames accumulate (a plain mean while the count
// is below the cap) towards the converged estimate; the same 8 frames
// unrotated (frame index 0) repeat one estimate and gain nothing. Raw SSAO
// (no blur); the converged estimate is the CPU reference's, 32 of a
// 64-sample kernel averaged over 16 rotated frames; RMSE over the surface.
TEST_F(AoTemporal, RotatedFramesAccumulateTowardsTheFullKernel) {
  const test::SyntheticGBuffer g = test::rayCast(test::boxCornerScene(), kSize);
  auto gbuffer = test::uploadGBuffer(g);
  ASSERT_TRUE(gbuffer);
  // One frame: SSAO with `samples` at `frameIndex`, then (when given) the
  // temporal pass; returns the final AO.
  auto run = [&](int samples, unsigned frameIndex, AoHistory* history) {
    graph::RenderGraph graph(kSize);
    auto aoInput = addAoInputPass(graph, shaders,
                                  {graph.importTexture("depth", gbuffer->depth),
                                   graph.importTexture("normals", gbuffer->normals), g.projection});
    EXPECT_TRUE(aoInput);
    SsaoSettings ssaoSettings;
    ssaoSettings.sampleCount = samples;
    ssaoSettings.frameIndex = frameIndex;
    auto ssao = addSsaoPass(graph, shaders, {*aoInput, g.projection}, ssaoSettings);
    EXPECT_TRUE(ssao);
    graph::Texture out = ssao->ao;
    if (history) {
      AoTemporalInputs inputs;
      inputs.ao = ssao->ao;
      inputs.aoInput = *aoInput;
      inputs.projection = g.projection;
      inputs.view = viewOf(test::boxCornerScene());
      inputs.sampleCount = samples;
      auto temporal = addAoTemporalPass(graph, shaders, inputs, enabled(32), *history);
      EXPECT_TRUE(temporal);
      out = temporal->ao;
    }
    graph.markOutput(out);
    EXPECT_TRUE(graph.compile(executor.limits()));
    EXPECT_TRUE(graph.execute(executor));
    return graph.outputTexture(out).readFloats();
  };
  std::vector<double> full(g.depth.size(), 0.0);
  const auto kernel64 = ao::ssaoKernel(64);
  ASSERT_TRUE(kernel64);
  for (unsigned f = 0; f < 16; ++f) {
    SsaoSettings s64;
    s64.kernelSize = 64;
    s64.sampleCount = 32;
    s64.frameIndex = f;
    auto cpuFrame = reference::ssaoReference(test::view(g), g.projection, *kernel64,
                                             ao::ssaoRotationNoise(), test::referenceSettings(s64));
    ASSERT_TRUE(cpuFrame) << cpuFrame.error().message;
    for (std::size_t i = 0; i < full.size(); ++i) full[i] += (*cpuFrame)[i] / 16.0;
  }
  auto rmse = [&](const std::vector<float>& v) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (g.depth[i] > 0.0f) {
        sum += (v[i] - full[i]) * (v[i] - full[i]);
        ++n;
      }
    return std::sqrt(sum / n);
  };
  const double single = rmse(run(4, 0, nullptr));
  AoHistory rotated, fixed;
  std::vector<float> accumulated, repeated;
  for (int k = 0; k < 8; ++k) {
    accumulated = run(4, rotated.frameIndex(), &rotated);
    repeated = run(4, 0, &fixed);
  }
  const double rotatedError = rmse(accumulated), fixedError = rmse(repeated);
  std::printf(
      "RMSE against converged: one 4-sample frame %.4f; 8 frames accumulated, rotated %.4f, "
      "unrotated %.4f\n",
      single, rotatedError, fixedError);
  EXPECT_GT(single, 0.01) << "the scene must occlude for this to mean anything";
  EXPECT_LT(rotatedError, 0.6 * single);
  EXPECT_GT(fixedError, 0.9 * single);
}

TEST_F(AoTemporal, SettingsAreCheckedAndDisabledIsAPassThrough) {
  graph::RenderGraph graph(kSize);
  auto depth = gpu::Texture2D::create("d", {kSize.x, kSize.y, gpu::TextureFormat::r16f});
  ASSERT_TRUE(depth);
  AoHistory history;
  AoTemporalInputs inputs;
  inputs.ao = graph.importTexture("ao", *depth);
  inputs.aoInput = graph.importTexture("ao input", *depth);
  inputs.projection = test::rayCast(test::boxCornerScene(), {4, 4}).projection;
  AoTemporalSettings s;
  auto off = addAoTemporalPass(graph, shaders, inputs, s, history);
  ASSERT_TRUE(off);
  EXPECT_EQ(off->ao, inputs.ao);
  EXPECT_FALSE(off->weight.valid());
  EXPECT_EQ(graph.passCount(), 0u);
  s.enabled = true;
  using Spoil = void (*)(AoTemporalSettings&);
  for (Spoil bad : {Spoil{[](AoTemporalSettings& t) { t.historySamples = -1; }},
                    Spoil{[](AoTemporalSettings& t) { t.depthTolerance = 0.0f; }},
                    Spoil{[](AoTemporalSettings& t) { t.depthTolerance = NAN; }},
                    Spoil{[](AoTemporalSettings& t) { t.normalCosMin = 1.5f; }},
                    Spoil{[](AoTemporalSettings& t) { t.frameSampleDivisor = 0; }},
                    Spoil{[](AoTemporalSettings& t) { t.frameSampleDivisor = 2; }}}) {
    AoTemporalSettings t = s;
    bad(t);
    auto r = addAoTemporalPass(graph, shaders, inputs, t, history);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("AO temporal"), std::string::npos) << r.error().message;
  }
  AoTemporalInputs badView = inputs;
  badView.view[3][0] = INFINITY;
  EXPECT_FALSE(addAoTemporalPass(graph, shaders, badView, s, history));
  AoTemporalInputs badProjection = inputs;
  badProjection.projection = glm::mat4(1.0f);
  EXPECT_FALSE(addAoTemporalPass(graph, shaders, badProjection, s, history));
  AoTemporalInputs noAo = inputs;
  noAo.ao = {};
  EXPECT_FALSE(addAoTemporalPass(graph, shaders, noAo, s, history));
  AoTemporalInputs zeroCount = inputs;
  zeroCount.sampleCount = 0;
  EXPECT_FALSE(addAoTemporalPass(graph, shaders, zeroCount, s, history));
}

}  // namespace
}  // namespace fovea::passes
