// The history resource kind without GL: how histories are imported, read,
// written, culled with their readers, and what is refused. That the graph
// advances them once per executed frame (which needs textures):
// tests/gpu/passes_temporal/temporal_culling_test.cpp.
#include "engine/graph/history.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/graph/render_graph.hpp"

namespace fovea::graph {
namespace {

using gpu::TextureFormat;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const TextureDesc colour = TextureDesc::sameAsOutput(TextureFormat::rgba8);
auto noop = [](const auto&, PassResources&) {};

History twoLayers() {
  return History("accumulation", {{"sum", TextureDesc::sameAsOutput(TextureFormat::rgba32f)},
                                  {"depth", TextureDesc::sameAsOutput(TextureFormat::r32f)}});
}

struct One {
  Texture out;
};
struct InOut {
  Texture in, out;
};

Texture source(RenderGraph& g, const std::string& name) {
  return g
      .addPass<One>(
          name, [&](PassBuilder& b, One& d) { d.out = b.write(b.create(name, colour)); }, noop)
      .out;
}
Texture filter(RenderGraph& g, const std::string& name, Texture in) {
  return g
      .addPass<InOut>(
          name,
          [&](PassBuilder& b, InOut& d) {
            d.in = b.read(in);
            d.out = b.write(b.create(name, colour));
          },
          noop)
      .out;
}
// Reads last frame's layer 0 and writes a texture (a reprojection).
Texture readsLastFrame(RenderGraph& g, const std::string& name, HistoryHandle h) {
  return g
      .addPass<InOut>(
          name,
          [&](PassBuilder& b, InOut& d) {
            d.in = b.readHistory(h, 0);
            d.out = b.write(b.create(name, colour));
          },
          noop)
      .out;
}
// Reads `in` and last frame, writes this frame's history and a texture
// (temporal accumulation).
Texture accumulates(RenderGraph& g, const std::string& name, HistoryHandle h, Texture in) {
  struct Data {
    Texture in, last, out;
    std::vector<Texture> next;
  };
  return g
      .addPass<Data>(
          name,
          [&](PassBuilder& b, Data& d) {
            d.in = b.read(in);
            d.last = b.readHistory(h, 0);
            d.next = b.writeHistory(h);
            d.out = b.write(b.create(name, colour));
          },
          noop)
      .out;
}

std::vector<std::string> culledNames(const RenderGraph& g) {
  std::vector<std::string> names;
  for (const auto& c : g.compiled().culled) names.push_back(c.name);
  return names;
}
std::string reasonOf(const RenderGraph& g, const std::string& pass) {
  for (const auto& c : g.compiled().culled)
    if (c.name == pass) return c.reason;
  return "(not culled)";
}

// The AO chain's shape: reproject (reads last frame) -> estimator -> temporal
// (reads and writes the history). Nothing of it is an output.
TEST(History, AChainNoOutputNeedsIsCulledHistoryAndAll) {
  History history = twoLayers();
  RenderGraph g({32, 16});
  const HistoryHandle h = g.importHistory(history);
  Texture count = readsLastFrame(g, "reproject", h);
  Texture ao = filter(g, "estimator", count);
  accumulates(g, "temporal", h, ao);
  Texture shown = source(g, "debug view");
  g.markOutput(shown);
  ASSERT_TRUE(g.compile());
  EXPECT_THAT(culledNames(g), ElementsAre("reproject", "estimator", "temporal"));
  EXPECT_EQ(reasonOf(g, "temporal"),
            "history 'accumulation' is read by no other live pass (a history is not an "
            "output); 'temporal' v1 is read by no pass and is not an output");
  EXPECT_EQ(reasonOf(g, "reproject"), "'reproject' v1 is read only by culled pass 'estimator'");
}

TEST(History, AChainWhoseOutputIsNeededRunsWhole) {
  History history = twoLayers();
  RenderGraph g({32, 16});
  const HistoryHandle h = g.importHistory(history);
  Texture count = readsLastFrame(g, "reproject", h);
  Texture ao = filter(g, "estimator", count);
  g.markOutput(accumulates(g, "temporal", h, ao));
  ASSERT_TRUE(g.compile());
  EXPECT_TRUE(g.compiled().culled.empty());
  EXPECT_EQ(g.compiled().order.size(), 3u);
}

// A writer whose only product is the history (a copy of this frame's
// luminance for the next frame's budget) lives while another live pass
// reads last frame's content, with the passes it needs, and is culled with
// that reader.
TEST(History, AWriterLivesWhileAnotherLivePassReadsTheHistory) {
  for (bool readerLive : {true, false}) {
    History history("luminance", {{"luminance", colour}});
    RenderGraph g({32, 16});
    const HistoryHandle h = g.importHistory(history);
    Texture plan = readsLastFrame(g, "budget", h);
    Texture lit = source(g, "lighting");
    struct Copy {
      Texture in;
      std::vector<Texture> next;
    };
    g.addPass<Copy>(
        "keep luminance",
        [&](PassBuilder& b, Copy& d) {
          d.in = b.read(lit);
          d.next = b.writeHistory(h);
        },
        noop);
    if (readerLive) g.markOutput(plan);
    ASSERT_TRUE(g.compile());
    if (readerLive) {
      EXPECT_TRUE(g.compiled().culled.empty()) << g.dump();
    } else {
      EXPECT_THAT(culledNames(g), ElementsAre("budget", "lighting", "keep luminance"));
      EXPECT_EQ(reasonOf(g, "keep luminance"),
                "history 'luminance' is read by no other live pass (a history is not an output)");
      EXPECT_EQ(reasonOf(g, "lighting"),
                "'lighting' v1 is read only by culled pass 'keep luminance'");
    }
  }
}

TEST(History, ImportingTwiceGivesOneHandleAndTheSizeOfTheGraph) {
  History history = twoLayers();
  EXPECT_EQ(history.size(), glm::ivec2(0, 0));
  RenderGraph g({48, 40});
  const HistoryHandle first = g.importHistory(history);
  EXPECT_EQ(g.importHistory(history), first);
  EXPECT_EQ(history.size(), glm::ivec2(48, 40));
  EXPECT_FALSE(history.valid());
  EXPECT_EQ(history.frameIndex(), 0u);
  RenderGraph other({8, 8});
  EXPECT_NE(other.importHistory(history), first);  // another graph's handle
}

TEST(History, ItsMisusesAreReportedTogetherAndNamed) {
  History history = twoLayers();
  RenderGraph g({32, 16});
  const HistoryHandle h = g.importHistory(history);
  RenderGraph other({32, 16});
  History elsewhere = twoLayers();
  const HistoryHandle foreign = other.importHistory(elsewhere);
  struct Data {
    Texture last, badLayer, rewritten, foreignRead;
    std::vector<Texture> next;
  };
  g.addPass<Data>(
      "first writer",
      [&](PassBuilder& b, Data& d) {
        d.last = b.readHistory(h, 0);
        d.badLayer = b.readHistory(h, 2);
        d.rewritten = b.write(d.last);
        d.foreignRead = b.readHistory(foreign, 0);
        d.next = b.writeHistory(h);
      },
      noop);
  g.addPass<Data>(
      "second writer", [&](PassBuilder& b, Data& d) { d.next = b.writeHistory(h); }, noop);
  g.addPass<Data>(
      "empty", [&](PassBuilder& b, Data& d) { d.last = b.readHistory(HistoryHandle{}, 0); }, noop);
  auto compiled = g.compile();
  ASSERT_FALSE(compiled);
  const std::string& message = compiled.error().message;
  EXPECT_THAT(message, HasSubstr("render graph: 5 errors:"));
  EXPECT_THAT(message, HasSubstr("pass 'first writer' reads layer 2 of history 'accumulation', "
                                 "which has 2 layers"));
  EXPECT_THAT(message, HasSubstr("pass 'first writer' writes 'sum (last frame)' of history "
                                 "'accumulation' with write(); a history is written through "
                                 "writeHistory()"));
  EXPECT_THAT(message, HasSubstr("pass 'first writer' reads a history handle from another "
                                 "render graph; expected one from this graph's importHistory()"));
  EXPECT_THAT(message, HasSubstr("passes 'first writer' and 'second writer' both write history "
                                 "'accumulation'; one pass writes a history each frame"));
  EXPECT_THAT(message, HasSubstr("pass 'empty' reads an empty history handle"));
}

TEST(History, ItsTexturesAreNotOutputs) {
  History history = twoLayers();
  RenderGraph g({32, 16});
  const HistoryHandle h = g.importHistory(history);
  struct Data {
    std::vector<Texture> next;
  };
  const auto& data = g.addPass<Data>(
      "writer", [&](PassBuilder& b, Data& d) { d.next = b.writeHistory(h); }, noop);
  ASSERT_EQ(data.next.size(), 2u);
  g.markOutput(data.next[0]);
  auto compiled = g.compile();
  ASSERT_FALSE(compiled);
  EXPECT_THAT(compiled.error().message,
              HasSubstr("markOutput: 'sum' is a history's texture, which cannot be an output"));
}

TEST(History, ALayerOfNoSizeIsRefused) {
  History history("tiny", {{"tiny", TextureDesc::absolute(TextureFormat::r8, 0, 4)}});
  RenderGraph g({32, 16});
  const HistoryHandle h = g.importHistory(history);
  g.markOutput(readsLastFrame(g, "reader", h));
  auto compiled = g.compile();
  ASSERT_FALSE(compiled);
  EXPECT_THAT(compiled.error().message,
              HasSubstr("history 'tiny' layer 'tiny' has size 0x4; expected 1x1 to 16384x16384"));
}

TEST(History, TheDumpNamesTheHistoryAndItsWriter) {
  History history = twoLayers();
  RenderGraph g({32, 16});
  const HistoryHandle h = g.importHistory(history);
  g.markOutput(accumulates(g, "temporal", h, source(g, "estimator")));
  ASSERT_TRUE(g.compile());
  const std::string dump = g.dump();
  EXPECT_THAT(dump, HasSubstr("reads  'sum (last frame)' v0"));
  EXPECT_THAT(dump, HasSubstr("writes 'sum' v1\n"));
  EXPECT_THAT(dump,
              HasSubstr("history 'accumulation': 2 layers, two slots; written by 'temporal'"));
}

}  // namespace
}  // namespace fovea::graph
