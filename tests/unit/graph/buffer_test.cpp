// Graph buffers without GL: the same validation, culling, aliasing and dump
// rules as textures (render_graph_test.cpp), for the buffer kind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/graph/render_graph.hpp"

namespace fovea::graph {
namespace {

using ::testing::HasSubstr;

struct One {
  Buffer out;
};
struct InOut {
  Buffer in, out;
};
struct Reader {
  Buffer in;
  Texture out;
};

const BufferDesc list{1024};
auto noop = [](const auto&, PassResources&) {};

// A pass that creates and writes a buffer.
Buffer source(RenderGraph& g, const std::string& name, const BufferDesc& desc = list) {
  return g
      .addPass<One>(
          name, [&](PassBuilder& b, One& d) { d.out = b.write(b.create(name, desc)); }, noop)
      .out;
}
// A pass that reads `in` and writes a new buffer.
Buffer filter(RenderGraph& g, const std::string& name, Buffer in, const BufferDesc& desc = list,
              const BufferNeeds& needs = {}) {
  return g
      .addPass<InOut>(
          name,
          [&](PassBuilder& b, InOut& d) {
            d.in = b.read(in, needs);
            d.out = b.write(b.create(name, desc));
          },
          noop)
      .out;
}
// A pass that reads a buffer and writes the graph's one output texture.
Texture shade(RenderGraph& g, const std::string& name, Buffer in) {
  const Texture out =
      g.addPass<Reader>(
           name,
           [&](PassBuilder& b, Reader& d) {
             d.in = b.read(in);
             d.out = b.write(b.create(name, TextureDesc::sameAsOutput(gpu::TextureFormat::rgba8)));
           },
           noop)
          .out;
  g.markOutput(out);
  return out;
}

std::string compileError(RenderGraph& g) {
  auto compiled = g.compile();
  return compiled ? std::string("(compiled)") : compiled.error().message;
}

TEST(GraphBuffers, AWriterLivesWhileALivePassReadsItsBufferAndIsCulledOtherwise) {
  RenderGraph g({64, 64});
  const Buffer lists = source(g, "light culling");
  shade(g, "lighting", lists);
  const Buffer unused = source(g, "tile lists");
  filter(g, "indirect args", unused);
  ASSERT_TRUE(g.compile()) << g.dump();
  ASSERT_EQ(g.compiled().order.size(), 2u);
  EXPECT_EQ(g.compiled().order[0], 0u);
  EXPECT_EQ(g.compiled().order[1], 1u);
  ASSERT_EQ(g.compiled().culled.size(), 2u);
  EXPECT_THAT(g.compiled().culled[0].reason,
              HasSubstr("'tile lists' v1 is read only by culled pass 'indirect args'"));
  EXPECT_THAT(g.compiled().culled[1].reason,
              HasSubstr("'indirect args' v1 is read by no pass and is not an output"));
  // Only the live buffer gets a physical buffer; textures are counted apart.
  ASSERT_EQ(g.compiled().bufferTransients.size(), 1u);
  EXPECT_EQ(g.compiled().bufferTransients[0].name, "light culling");
  EXPECT_EQ(g.compiled().transients.size(), 1u);
}

TEST(GraphBuffers, AMarkedOutputBufferKeepsItsWriterAndIsNeverReused) {
  RenderGraph g({8, 8});
  const Buffer a = source(g, "a");
  g.markOutput(a);
  const Buffer b = source(g, "b");
  shade(g, "reader", b);
  ASSERT_TRUE(g.compile()) << g.dump();
  EXPECT_TRUE(g.compiled().culled.empty());
  // a lives to the frame's end, so b (same size, used later) cannot take its buffer.
  ASSERT_EQ(g.compiled().bufferSlots.size(), 2u);
  EXPECT_EQ(g.compiled().bufferTransients[0].lastUse, static_cast<int>(g.compiled().order.size()));
}

TEST(GraphBuffers, BuffersOfOneSizeWithDisjointLifetimesShareOneAndOtherSizesNever) {
  RenderGraph g({8, 8});
  const Buffer a = source(g, "a");
  const Buffer b = filter(g, "b", a);  // a's last use
  const Buffer c = filter(g, "c", b);  // same size as a, first used after a's last use
  const Buffer d = filter(g, "d", c, BufferDesc{512});
  shade(g, "out", d);
  ASSERT_TRUE(g.compile()) << g.dump();
  const auto& t = g.compiled().bufferTransients;
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].slot, t[2].slot) << g.dump();
  EXPECT_NE(t[0].slot, t[1].slot);
  EXPECT_NE(t[3].slot, t[0].slot);
  EXPECT_NE(t[3].slot, t[1].slot);
  EXPECT_EQ(g.compiled().bufferSlots.size(), 3u);
  EXPECT_EQ(g.compiled().bufferSlots[static_cast<size_t>(t[3].slot)], BufferDesc{512});
  // Buffers never take a texture's slot: the textures are assigned apart.
  EXPECT_EQ(g.compiled().slots.size(), 1u);
  const std::string dump = g.dump();
  EXPECT_THAT(dump, HasSubstr("4 transient buffers in 3 physical"));
  EXPECT_THAT(dump, HasSubstr("physical buffers:"));
  EXPECT_THAT(dump, HasSubstr("1024 bytes: 'a' (passes 0-1), 'c' (passes 2-3)  <- shared"));
  EXPECT_THAT(dump, HasSubstr("reads  'c' v1"));
  EXPECT_THAT(g.dumpGraphviz(), HasSubstr("shape=cylinder, label=\"d v1"));
}

TEST(GraphBuffers, ReadingANeverWrittenBufferIsAnErrorNamingPassAndBuffer) {
  RenderGraph g({8, 8});
  Buffer never;
  g.addPass<One>(
      "maker", [&](PassBuilder& b, One&) { never = b.create("tile lists", list); }, noop);
  shade(g, "lighting", never);
  EXPECT_THAT(compileError(g),
              HasSubstr("pass 'lighting' reads 'tile lists' v0 but no pass writes it before"));
}

TEST(GraphBuffers, EmptyForeignAndTwiceWrittenHandlesAreErrorsSayingBuffer) {
  RenderGraph other({8, 8});
  const Buffer foreign = source(other, "elsewhere");
  RenderGraph g({8, 8});
  shade(g, "empty reader", Buffer{});
  shade(g, "foreign reader", foreign);
  Buffer base;
  g.addPass<One>(
      "maker", [&](PassBuilder& b, One&) { base = b.create("args", list); }, noop);
  g.addPass<One>(
      "first", [&](PassBuilder& b, One& d) { d.out = b.write(base); }, noop);
  g.addPass<One>(
      "second", [&](PassBuilder& b, One& d) { d.out = b.write(base); }, noop);
  const std::string error = compileError(g);
  EXPECT_THAT(error, HasSubstr("pass 'empty reader' reads an empty buffer handle"));
  EXPECT_THAT(error,
              HasSubstr("pass 'foreign reader' reads a buffer handle from another render graph"));
  EXPECT_THAT(error, HasSubstr("passes 'first' and 'second' both write 'args' v1"));
}

TEST(GraphBuffers, AZeroSizedBufferAndATooSmallOneForItsReaderFailCompileNamingBoth) {
  RenderGraph g({8, 8});
  const Buffer empty = source(g, "empty lists", BufferDesc{0});
  shade(g, "reader", empty);
  const Buffer small = source(g, "lights", BufferDesc{96});
  filter(g, "light culling", small, list, BufferNeeds{.minSizeBytes = 144});
  g.markOutput(filter(g, "fits", small, list, BufferNeeds{.minSizeBytes = 96}));
  const std::string error = compileError(g);
  EXPECT_THAT(error, HasSubstr("2 errors"));
  EXPECT_THAT(error, HasSubstr("buffer 'empty lists' (created by pass 'empty lists') has size 0 "
                               "bytes; expected at least 1"));
  EXPECT_THAT(error, HasSubstr("pass 'light culling' needs buffer 'lights' of at least 144 bytes; "
                               "it is 96 bytes"));
}

TEST(GraphBuffers, AnUploadedBufferHasContentAtVersionZeroAndSetupCanAskItsSize) {
  RenderGraph g({8, 8});
  const Buffer lights = g.uploadBuffer("point lights", std::vector<std::byte>(96));
  const Buffer lists = filter(g, "light culling", lights, list, {.minSizeBytes = 96});
  const Texture lit =
      g.addPass<Reader>(
           "lighting",
           [&](PassBuilder& b, Reader& d) {
             b.read(lights);
             d.in = b.read(lists);
             d.out = b.write(b.create("lit", TextureDesc::sameAsOutput(gpu::TextureFormat::rgba8)));
             EXPECT_EQ(b.describe(lights).sizeBytes, 96u);
             EXPECT_EQ(b.describe(Buffer{}).sizeBytes, 0u);
           },
           noop)
          .out;
  g.markOutput(lit);
  // Reading version 0 of an uploaded buffer is not a read of a never-written transient.
  ASSERT_TRUE(g.compile()) << compileError(g);
  EXPECT_TRUE(g.compiled().culled.empty());
}

TEST(GraphBuffers, AnUploadedBufferNoLivePassReadsGetsNoBuffer) {
  RenderGraph g({8, 8});
  const Buffer lights = g.uploadBuffer("point lights", std::vector<std::byte>(96));
  g.uploadBuffer("unread", std::vector<std::byte>(16));
  const Buffer culled = filter(g, "culled", lights);
  (void)culled;
  shade(g, "lighting", lights);
  ASSERT_TRUE(g.compile()) << g.dump();
  ASSERT_EQ(g.compiled().bufferTransients.size(), 1u);
  EXPECT_EQ(g.compiled().bufferTransients[0].name, "point lights");
  EXPECT_EQ(g.compiled().bufferSlots[0], BufferDesc{96});
}

TEST(GraphBuffers, AnUploadedBufferIsBusyFromTheFirstPass) {
  RenderGraph g({8, 8});
  const Buffer early = source(g, "early", BufferDesc{96});
  const Buffer mid = filter(g, "mid", early);
  const Buffer lights = g.uploadBuffer("point lights", std::vector<std::byte>(96));
  g.markOutput(g.addPass<Reader>(
                    "lighting",
                    [&](PassBuilder& b, Reader& d) {
                      b.read(lights);
                      d.in = b.read(mid);
                      d.out = b.write(
                          b.create("lit", TextureDesc::sameAsOutput(gpu::TextureFormat::rgba8)));
                    },
                    noop)
                   .out);
  ASSERT_TRUE(g.compile()) << g.dump();
  EXPECT_EQ(g.resourceName(lights), "point lights");
  // "early" is done after pass 1, but the upload filled its buffer before
  // pass 0: the two may not share one buffer.
  const auto& t = g.compiled().bufferTransients;
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[2].name, "point lights");
  EXPECT_EQ(t[2].firstUse, 0);
  EXPECT_NE(t[0].slot, t[2].slot);
}

}  // namespace
}  // namespace fovea::graph
