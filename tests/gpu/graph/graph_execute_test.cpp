// The render graph on the headless context: real passes, real textures,
// pixels compared with values computed on the CPU.
#include <cstring>
#include <span>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/gpu/fullscreen_triangle.hpp"
#include "engine/gpu/program.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/graph/render_graph.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::graph {
namespace {

using gpu::TextureFormat;

// The CPU side of shaders/include/test_pattern.glsl, written independently.
std::uint32_t cpuPattern(std::uint32_t x, std::uint32_t y) {
  return (x * 31u + y * 17u) ^ (x << 3u);
}

std::vector<std::uint32_t> readUints(const gpu::Texture2D& texture) {
  const auto bytes = texture.readBytes();
  std::vector<std::uint32_t> values(bytes.size() / 4);
  std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

class GraphExecute : public ::testing::Test {
 protected:
  void SetUp() override {
    auto fill = shaders.program(gpu::fullscreenProgram("test_fill", "test/fill_pattern.frag"));
    ASSERT_TRUE(fill) << fill.error().message;
    auto combine = shaders.program(
        gpu::fullscreenProgram("test_combine", "test/combine_pattern.frag", {{"SCALE", "3u"}}));
    ASSERT_TRUE(combine) << combine.error().message;
    fillProgram = *fill;
    combineProgram = *combine;
  }

  struct FillData {
    Texture pattern;
  };
  struct CombineData {
    Texture pattern, combined;
  };

  Texture addFill(RenderGraph& graph) {
    return graph
        .addPass<FillData>(
            "fill",
            [&](PassBuilder& b, FillData& d) {
              d.pattern =
                  b.write(b.create("pattern", TextureDesc::sameAsOutput(TextureFormat::r32ui)));
            },
            [this](const FillData& d, PassResources& r) {
              r.framebuffer({d.pattern}).bind();
              fillProgram->use();
              triangle.draw();
            })
        .pattern;
  }

  // Combines into `target` if given (an imported texture), else into a new transient.
  Texture addCombine(RenderGraph& graph, Texture pattern, Texture target = {}) {
    return graph
        .addPass<CombineData>(
            "combine",
            [&](PassBuilder& b, CombineData& d) {
              d.pattern = b.read(pattern);
              d.combined = b.write(
                  target.valid()
                      ? target
                      : b.create("combined", TextureDesc::sameAsOutput(TextureFormat::r32ui)));
            },
            [this](const CombineData& d, PassResources& r) {
              r.framebuffer({d.combined}).bind();
              glBindTextureUnit(0, r.texture(d.pattern).id());
              combineProgram->use();
              triangle.draw();
            })
        .combined;
  }

  void expectCombinedPattern(const std::vector<std::uint32_t>& values, int width, int height) {
    int mismatches = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const auto ux = static_cast<std::uint32_t>(x), uy = static_cast<std::uint32_t>(y);
        const std::uint32_t right =
            cpuPattern(std::min(ux + 1, static_cast<std::uint32_t>(width - 1)), uy);
        const std::uint32_t expected = cpuPattern(ux, uy) * 3u + right;
        if (values[static_cast<size_t>(y * width + x)] != expected && mismatches++ < 5)
          ADD_FAILURE() << "pixel (" << x << ", " << y
                        << "): " << values[static_cast<size_t>(y * width + x)] << ", expected "
                        << expected;
      }
    EXPECT_EQ(mismatches, 0);
  }

  gpu::ShaderLibrary shaders;
  const gpu::Program* fillProgram = nullptr;
  const gpu::Program* combineProgram = nullptr;
  gpu::FullscreenTriangle triangle;
  Executor executor{test::glContext().info()};
};

TEST_F(GraphExecute, TwoPassesMatchTheCpuPixelForPixel) {
  // An odd size catches row-pitch and rounding mistakes.
  RenderGraph graph({37, 23});
  Texture combined = addCombine(graph, addFill(graph));
  graph.markOutput(combined);
  ASSERT_TRUE(graph.compile(executor.limits()));
  ASSERT_TRUE(graph.execute(executor));
  expectCombinedPattern(readUints(graph.outputTexture(combined)), 37, 23);

  const gpu::FrameTimings& timings = executor.timings();
  ASSERT_EQ(timings.passes.size(), 2u);
  EXPECT_EQ(timings.passes[0].name, "fill");
  EXPECT_EQ(timings.passes[1].name, "combine");
  EXPECT_EQ(timings.mode, gpu::chooseTimingMode(test::glContext().info()));
  std::printf("%s", graph.dump().c_str());
}

TEST_F(GraphExecute, WritingAnImportedTextureMakesItTheOutput) {
  auto external = gpu::Texture2D::create("external result", {16, 16, TextureFormat::r32ui});
  ASSERT_TRUE(external);
  RenderGraph graph({16, 16});
  Texture imported = graph.importTexture("result", *external);
  addCombine(graph, addFill(graph), imported);
  ASSERT_TRUE(graph.compile(executor.limits()));
  EXPECT_EQ(graph.compiled().order.size(), 2u);
  ASSERT_TRUE(graph.execute(executor));
  expectCombinedPattern(readUints(*external), 16, 16);
}

// A host that deletes its target and makes a new one (a new display, a
// resize) may get the same GL name back (Mesa does not reuse names; other
// drivers do). A framebuffer cached over the old texture still holds the old
// storage: reused for the new texture, the frame would draw where no one
// reads; kept, it would hold the deleted texture's memory forever (this
// test's 6 targets left 8 framebuffers before the cache was keyed by
// texture serials and dropped unused entries).
TEST_F(GraphExecute, FramebuffersOverDeletedImportedTexturesAreNeitherReusedNorKept) {
  int namesReused = 0;
  GLuint previousName = 0;
  for (int round = 0; round < 6; ++round) {
    auto target = gpu::Texture2D::create("target", {16, 16, TextureFormat::r32ui});
    ASSERT_TRUE(target);
    namesReused += target->id() == previousName;
    previousName = target->id();
    const std::vector<std::uint32_t> zeros(16 * 16, 0u);
    target->upload(std::as_bytes(std::span(zeros)));
    RenderGraph graph({16, 16});
    addCombine(graph, addFill(graph), graph.importTexture("result", *target));
    ASSERT_TRUE(graph.compile(executor.limits()));
    ASSERT_TRUE(graph.execute(executor));
    expectCombinedPattern(readUints(*target), 16, 16);
  }
  std::printf("the driver reused a deleted target's name %d of 5 times\n", namesReused);
  for (int i = 0; i < 4; ++i) {
    RenderGraph graph({16, 16});
    graph.markOutput(addCombine(graph, addFill(graph)));
    ASSERT_TRUE(graph.compile(executor.limits()));
    ASSERT_TRUE(graph.execute(executor));
  }
  EXPECT_EQ(executor.framebufferCount(), 2u) << "framebuffers over deleted targets are dropped";
}

TEST_F(GraphExecute, CulledPassTexturesAreNeverAllocated) {
  RenderGraph graph({32, 32});
  Texture combined = addCombine(graph, addFill(graph));
  graph.markOutput(combined);
  bool unusedRan = false;
  struct Unused {
    Texture t;
  };
  graph.addPass<Unused>(
      "unused debug view",
      [&](PassBuilder& b, Unused& d) {
        d.t = b.write(b.create("debug", TextureDesc::absolute(TextureFormat::rgba32f, 77, 77)));
      },
      [&](const Unused&, PassResources&) { unusedRan = true; });
  ASSERT_TRUE(graph.compile(executor.limits()));
  ASSERT_EQ(graph.compiled().culled.size(), 1u);

  const auto before = gpu::textureStats().created;
  ASSERT_TRUE(graph.execute(executor));
  // Two live transients (pattern, combined) overlap in "combine": two textures, no more.
  EXPECT_EQ(gpu::textureStats().created - before, 2u);
  EXPECT_FALSE(unusedRan);
  EXPECT_EQ(executor.pool().size(), 2u);
}

TEST_F(GraphExecute, PoolReusesTexturesAcrossFramesAndFreesStaleOnes) {
  auto frame = [&](glm::ivec2 size) {
    RenderGraph graph(size);
    Texture combined = addCombine(graph, addFill(graph));
    graph.markOutput(combined);
    EXPECT_TRUE(graph.compile(executor.limits()));
    EXPECT_TRUE(graph.execute(executor));
    expectCombinedPattern(readUints(graph.outputTexture(combined)), size.x, size.y);
  };
  frame({24, 24});
  const auto afterFirst = gpu::textureStats().created;
  frame({24, 24});
  frame({24, 24});
  EXPECT_EQ(gpu::textureStats().created, afterFirst) << "same graph, same textures";
  EXPECT_EQ(executor.framebufferCount(), 2u);

  // A resize: new textures; the 24x24 ones go after retainFrames (3) unused frames.
  for (int i = 0; i < 5; ++i) frame({40, 30});
  EXPECT_EQ(executor.pool().size(), 2u);
  EXPECT_EQ(executor.framebufferCount(), 2u) << "framebuffers over freed textures are dropped";
}

TEST_F(GraphExecute, OversizedTransientFailsAtCompileBeforeAnyGlCall) {
  RenderGraph graph({test::glContext().info().maxTextureSize + 1, 8});
  graph.markOutput(addFill(graph));
  const auto before = gpu::textureStats().created;
  auto result = graph.compile(executor.limits());
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, ::testing::HasSubstr("above GL_MAX_TEXTURE_SIZE"));
  EXPECT_EQ(gpu::textureStats().created, before);
  EXPECT_FALSE(graph.execute(executor));
}

}  // namespace
}  // namespace fovea::graph
