// Render graph logic without GL: setup and compile only.
#include "engine/graph/render_graph.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace fovea::graph {
namespace {

using gpu::TextureFormat;
using ::testing::HasSubstr;

struct One {
  Texture out;
};
struct InOut {
  Texture in, out;
};

const TextureDesc colour = TextureDesc::sameAsOutput(TextureFormat::rgba8);
const TextureDesc single = TextureDesc::sameAsOutput(TextureFormat::r8);
auto noop = [](const auto&, PassResources&) {};

// A pass that creates and writes a texture.
Texture source(RenderGraph& g, const std::string& name, const TextureDesc& desc = colour) {
  return g
      .addPass<One>(
          name, [&](PassBuilder& b, One& d) { d.out = b.write(b.create(name, desc)); }, noop)
      .out;
}
// A pass that reads `in` and writes a new texture.
Texture filter(RenderGraph& g, const std::string& name, Texture in,
               const TextureDesc& desc = colour) {
  return g
      .addPass<InOut>(
          name,
          [&](PassBuilder& b, InOut& d) {
            d.in = b.read(in);
            d.out = b.write(b.create(name, desc));
          },
          noop)
      .out;
}

std::vector<std::string> orderNames(const RenderGraph& g, const std::vector<std::string>& all) {
  std::vector<std::string> names;
  for (auto p : g.compiled().order) names.push_back(all[p]);
  return names;
}

TEST(RenderGraph, CullsPassesNoOutputNeedsAndSaysWhy) {
  RenderGraph g({64, 64});
  Texture a = source(g, "a");
  Texture b = filter(g, "b", a);
  Texture unused = source(g, "c");
  filter(g, "d", unused);  // reads c's texture, but nothing reads d's
  g.markOutput(b);
  ASSERT_TRUE(g.compile());
  EXPECT_THAT(orderNames(g, {"a", "b", "c", "d"}), ::testing::ElementsAre("a", "b"));
  ASSERT_EQ(g.compiled().culled.size(), 2u);
  EXPECT_EQ(g.compiled().culled[0].name, "c");
  EXPECT_THAT(g.compiled().culled[0].reason, HasSubstr("'c' v1 is read only by culled pass 'd'"));
  EXPECT_EQ(g.compiled().culled[1].name, "d");
  EXPECT_THAT(g.compiled().culled[1].reason, HasSubstr("'d' v1 is read by no pass"));
  // The culled passes' textures get no physical texture at all.
  for (const auto& t : g.compiled().transients) EXPECT_TRUE(t.name == "a" || t.name == "b");
}

TEST(RenderGraph, SideEffectAndKeepSurviveCulling) {
  RenderGraph g({8, 8});
  g.addPass<One>(
      "readback", [&](PassBuilder& b, One&) { b.sideEffect(); }, noop);
  g.addPass<One>(
      "debug",
      [&](PassBuilder& b, One& d) {
        d.out = b.write(b.create("debug", single));
        b.keep();
      },
      noop);
  g.addPass<One>(
      "idle", [](PassBuilder&, One&) {}, noop);
  ASSERT_TRUE(g.compile());
  EXPECT_THAT(orderNames(g, {"readback", "debug", "idle"}),
              ::testing::ElementsAre("readback", "debug"));
  ASSERT_EQ(g.compiled().culled.size(), 1u);
  EXPECT_EQ(g.compiled().culled[0].reason, "writes nothing and has no side effect");
}

TEST(RenderGraph, EachWriteMakesANewVersionAndReadersFollowIt) {
  RenderGraph g({16, 16});
  Texture v1 = source(g, "target");
  EXPECT_EQ(v1.version(), 1u);
  const auto& accumulate = g.addPass<InOut>(
      "accumulate",
      [&](PassBuilder& b, InOut& d) {
        d.in = b.read(v1);
        d.out = b.write(v1);
      },
      noop);
  EXPECT_EQ(accumulate.out.version(), 2u);
  EXPECT_EQ(accumulate.out.resource(), v1.resource());
  Texture final = filter(g, "final", accumulate.out);
  g.markOutput(final);
  ASSERT_TRUE(g.compile());
  EXPECT_THAT(orderNames(g, {"target", "accumulate", "final"}),
              ::testing::ElementsAre("target", "accumulate", "final"));
}

TEST(RenderGraph, ReadersOfAVersionRunBeforeItIsOverwritten) {
  // "early" reads x v1 and "overwrite" writes x v2; "late" needs both. The
  // order must put early before overwrite even if early is declared later.
  RenderGraph g({16, 16});
  Texture x = source(g, "x");
  const auto& early = g.addPass<InOut>(
      "early",
      [&](PassBuilder& b, InOut& d) {
        d.in = b.read(x);
        d.out = b.write(b.create("early", colour));
      },
      noop);
  const auto& overwrite = g.addPass<InOut>(
      "overwrite", [&](PassBuilder& b, InOut& d) { d.out = b.write(x); }, noop);
  const auto& late = g.addPass<InOut>(
      "late",
      [&](PassBuilder& b, InOut& d) {
        d.in = b.read(early.out);
        b.read(overwrite.out);
        d.out = b.write(b.create("late", colour));
      },
      noop);
  g.markOutput(late.out);
  ASSERT_TRUE(g.compile());
  EXPECT_THAT(orderNames(g, {"x", "early", "overwrite", "late"}),
              ::testing::ElementsAre("x", "early", "overwrite", "late"));
}

TEST(RenderGraph, TransientsWithDisjointLifetimesShareATexture) {
  // a -> b -> c -> d, all the same descriptor: a lives over passes 0-1, b 1-2,
  // c 2-3, d 3-end (output). a and c can share; b and d can share with
  // nothing that overlaps them... b's lifetime 1-2 and d's 3-end are disjoint
  // too, so two physical textures serve four transients.
  RenderGraph g({32, 32});
  Texture a = source(g, "a");
  Texture b = filter(g, "b", a);
  Texture c = filter(g, "c", b);
  Texture d = filter(g, "d", c);
  g.markOutput(d);
  ASSERT_TRUE(g.compile());
  const auto& t = g.compiled().transients;
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(g.compiled().slots.size(), 2u);
  EXPECT_EQ(t[0].slot, t[2].slot);  // a, c
  EXPECT_EQ(t[1].slot, t[3].slot);  // b, d
  EXPECT_NE(t[0].slot, t[1].slot);
  EXPECT_EQ(t[0].firstUse, 0);
  EXPECT_EQ(t[0].lastUse, 1);
  EXPECT_EQ(t[3].lastUse, 4);  // output: lives to the end of the frame
}

TEST(RenderGraph, DifferentDescriptorsNeverShare) {
  RenderGraph g({32, 32});
  Texture a = source(g, "a", single);
  Texture b = filter(g, "b", a, colour);
  Texture c = filter(g, "c", b, TextureDesc::fractionOfOutput(TextureFormat::r8, 0.5f));
  g.markOutput(c);
  ASSERT_TRUE(g.compile());
  EXPECT_EQ(g.compiled().slots.size(), 3u);
}

TEST(RenderGraph, AnOutputIsNeverReusedInTheFrame) {
  RenderGraph g({32, 32});
  Texture a = source(g, "a");
  g.markOutput(a);
  Texture b = filter(g, "b", a);
  Texture c = filter(g, "c", b);
  g.markOutput(c);
  ASSERT_TRUE(g.compile());
  const auto& t = g.compiled().transients;
  EXPECT_NE(t[0].slot, t[2].slot);  // a is an output: c must not overwrite it
  EXPECT_EQ(g.compiled().slots.size(), 3u);
}

TEST(RenderGraph, ReadingANeverWrittenTransientIsAnError) {
  RenderGraph g({8, 8});
  g.addPass<InOut>(
      "blur",
      [&](PassBuilder& b, InOut& d) {
        d.in = b.read(b.create("ao", single));
        d.out = b.write(b.create("blurred", single));
        b.keep();
      },
      noop);
  auto result = g.compile();
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, HasSubstr("pass 'blur' reads 'ao' v0 but no pass writes it"));
}

TEST(RenderGraph, AHandleFromAnotherGraphIsAnError) {
  RenderGraph other({8, 8});
  Texture foreign = source(other, "foreign");
  RenderGraph g({8, 8});
  filter(g, "consumer", foreign);
  auto result = g.compile();
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message,
              HasSubstr("pass 'consumer' reads a texture handle from another render graph"));
}

TEST(RenderGraph, TwoPassesWritingTheSameVersionIsAnError) {
  RenderGraph g({8, 8});
  Texture v1 = source(g, "shared");
  g.addPass<One>(
      "first", [&](PassBuilder& b, One& d) { d.out = b.write(v1); }, noop);
  g.addPass<One>(
      "second", [&](PassBuilder& b, One& d) { d.out = b.write(v1); }, noop);
  auto result = g.compile();
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message,
              HasSubstr("passes 'first' and 'second' both write 'shared' v2"));
}

TEST(RenderGraph, ReadingAnOverwrittenVersionIsAnError) {
  RenderGraph g({8, 8});
  Texture v1 = source(g, "x");
  g.addPass<One>(
      "overwrite", [&](PassBuilder& b, One& d) { d.out = b.write(v1); }, noop);
  filter(g, "stale", v1);
  auto result = g.compile();
  ASSERT_FALSE(result);
  EXPECT_THAT(
      result.error().message,
      HasSubstr("pass 'stale' reads 'x' v1 but pass 'overwrite' has already written 'x' v2"));
}

TEST(RenderGraph, APassReadingItsOwnOutputIsRefused) {
  RenderGraph g({8, 8});
  g.addPass<InOut>(
      "feedback",
      [&](PassBuilder& b, InOut& d) {
        d.out = b.write(b.create("loop", single));
        d.in = b.read(d.out);
        b.keep();
      },
      noop);
  auto result = g.compile();
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message,
              HasSubstr("pass 'feedback' reads 'loop' v1, which it writes itself"));
}

TEST(RenderGraph, EmptyAndOversizedTexturesAreErrorsNamingThePass) {
  RenderGraph empty({0, 0});
  source(empty, "gbuffer");
  auto result = empty.compile();
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message,
              HasSubstr("texture 'gbuffer' (created by pass 'gbuffer') has size 0x0"));

  RenderGraph huge({64, 64});
  huge.markOutput(source(huge, "big", TextureDesc::absolute(TextureFormat::r8, 40000, 8)));
  result = huge.compile({16384});
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, HasSubstr("40000x8, above GL_MAX_TEXTURE_SIZE 16384"));
}

// A pass states what it needs of a texture it reads; compile() names the
// pass, the texture, the need and what the texture is.
Texture needing(RenderGraph& g, const std::string& name, Texture in, const TextureNeeds& needs) {
  return g
      .addPass<InOut>(
          name,
          [&](PassBuilder& b, InOut& d) {
            d.in = b.read(in, needs);
            d.out = b.write(b.create(name, colour));
          },
          noop)
      .out;
}

TEST(RenderGraph, APassNeedingAnotherSizeOrFormatFailsCompileNamingBoth) {
  RenderGraph g({64, 32});
  const Texture half =
      source(g, "half depth", TextureDesc::fractionOfOutput(TextureFormat::r32f, 0.5f));
  g.markOutput(needing(g, "ssao", half, {.format = TextureFormat::r32f, .outputSize = true}));
  auto result = g.compile();
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message,
              HasSubstr("pass 'ssao' needs 'half depth' as 64x32 r32f (the graph's output size); "
                        "it is 32x16 r32f"));

  RenderGraph formats({8, 8});
  formats.markOutput(
      needing(formats, "lighting", source(formats, "normals"), {.format = TextureFormat::rg16f}));
  result = formats.compile();
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message,
              HasSubstr("pass 'lighting' needs 'normals' as 8x8 rg16f; it is 8x8 rgba8"));

  RenderGraph fine({8, 8});
  fine.markOutput(needing(fine, "blur", source(fine, "ao", single),
                          {.format = TextureFormat::r8, .outputSize = true}));
  EXPECT_TRUE(fine.compile());
}

TEST(RenderGraph, SetupCanAskWhatATextureIs) {
  RenderGraph g({40, 20});
  const Texture quarter = source(g, "q", TextureDesc::fractionOfOutput(TextureFormat::r16f, 0.25f));
  ResolvedTextureDesc seen, empty{1, 1, TextureFormat::r8};
  g.addPass<InOut>(
      "reader",
      [&](PassBuilder& b, InOut& d) {
        seen = b.describe(quarter);
        empty = b.describe(Texture{});
        EXPECT_EQ(b.outputSize(), glm::ivec2(40, 20));
        d.in = b.read(quarter);
        b.keep();
      },
      noop);
  EXPECT_EQ(seen, (ResolvedTextureDesc{10, 5, TextureFormat::r16f}));
  EXPECT_EQ(empty, (ResolvedTextureDesc{0, 0, TextureFormat::rgba8}));
}

TEST(RenderGraph, SeveralErrorsAreAllReported) {
  RenderGraph g({8, 8});
  g.addPass<InOut>(
      "p",
      [&](PassBuilder& b, InOut& d) {
        d.in = b.read(b.create("never", single));
        d.out = b.write(Texture{});
        b.keep();
      },
      noop);
  auto result = g.compile();
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, HasSubstr("2 errors"));
  EXPECT_THAT(result.error().message, HasSubstr("writes an empty texture handle"));
}

TEST(RenderGraph, DumpNamesCulledPassesAndSharedTextures) {
  RenderGraph g({32, 32});
  Texture a = source(g, "a");
  Texture b = filter(g, "b", a);
  Texture c = filter(g, "c", b);
  g.markOutput(filter(g, "d", c));
  source(g, "orphan", single);
  ASSERT_TRUE(g.compile());
  const std::string text = g.dump();
  EXPECT_THAT(text, HasSubstr("5 passes (4 run, 1 culled)"));
  EXPECT_THAT(text, HasSubstr("orphan: 'orphan' v1 is read by no pass and is not an output"));
  EXPECT_THAT(text, HasSubstr("<- shared"));
  const std::string dot = g.dumpGraphviz();
  EXPECT_THAT(dot, HasSubstr("digraph render_graph"));
  EXPECT_THAT(dot, HasSubstr("style=dashed"));  // the culled pass
}

}  // namespace
}  // namespace fovea::graph
