// A graph::History on the headless context: what a frame writes is what the
// next frame reads as last frame's, a later pass of the same frame still
// reads last frame's (the graph advances the history after the frame, never
// inside a pass), the advance and its onAdvance run once per executed frame,
// and a graph of another size drops the content.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/graph/history.hpp"
#include "engine/graph/render_graph.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::graph {
namespace {

using gpu::TextureFormat;

std::vector<std::uint32_t> readUints(const gpu::Texture2D& texture) {
  const auto bytes = texture.readBytes();
  std::vector<std::uint32_t> values(bytes.size() / 4);
  std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

class HistoryExecute : public ::testing::Test {
 protected:
  // One frame: "write" fills this frame's history with `value`; "read last",
  // declared after it, copies last frame's content into an output. Returns
  // what "read last" saw.
  std::vector<std::uint32_t> frame(glm::ivec2 size, std::uint32_t value) {
    RenderGraph graph(size);
    const HistoryHandle h = graph.importHistory(history);
    validAtSetup = history.valid();
    struct Write {
      std::vector<Texture> next;
    };
    graph.addPass<Write>(
        "write",
        [&](PassBuilder& b, Write& d) {
          d.next = b.writeHistory(
              h, [this, value] { log.push_back("advance " + std::to_string(value)); });
        },
        [this, value](const Write& d, PassResources& r) {
          log.push_back("write " + std::to_string(value));
          glClearTexImage(r.texture(d.next[0]).id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &value);
        });
    struct Read {
      Texture last, seen;
    };
    const auto& read = graph.addPass<Read>(
        "read last",
        [&](PassBuilder& b, Read& d) {
          d.last = b.readHistory(h, 0);
          const ResolvedTextureDesc layer = b.describe(d.last);
          d.seen = b.write(
              b.create("seen", TextureDesc::absolute(layer.format, layer.width, layer.height)));
        },
        [this, value](const Read& d, PassResources& r) {
          log.push_back("read " + std::to_string(value));
          const glm::ivec2 s = r.size(d.seen);
          glCopyImageSubData(r.texture(d.last).id(), GL_TEXTURE_2D, 0, 0, 0, 0,
                             r.texture(d.seen).id(), GL_TEXTURE_2D, 0, 0, 0, 0, s.x, s.y, 1);
        });
    graph.markOutput(read.seen);
    auto compiled = graph.compile(executor.limits());
    EXPECT_TRUE(compiled) << (compiled ? "" : compiled.error().message);
    if (!compiled) return {};
    // "write" lives though nothing reads this frame's history: "read last"
    // reads the history, so its writer must advance it.
    EXPECT_TRUE(graph.compiled().culled.empty()) << graph.dump();
    auto executed = graph.execute(executor);
    EXPECT_TRUE(executed) << (executed ? "" : executed.error().message);
    if (!executed) return {};
    return readUints(graph.outputTexture(read.seen));
  }

  History history{"counter", {{"value", TextureDesc::absolute(TextureFormat::r32ui, 4, 4)}}};
  bool validAtSetup = false;
  std::vector<std::string> log;
  Executor executor{test::glContext().info()};
};

TEST_F(HistoryExecute, EachFrameReadsWhatTheFrameBeforeWroteAndTheGraphAdvancesAfterTheFrame) {
  frame({16, 16}, 1);
  EXPECT_FALSE(validAtSetup);  // nothing written yet: the content is not to be read
  EXPECT_TRUE(history.valid());
  EXPECT_EQ(history.frameIndex(), 1u);
  for (std::uint32_t value = 2; value <= 4; ++value) {
    const std::vector<std::uint32_t> seen = frame({16, 16}, value);
    EXPECT_TRUE(validAtSetup);
    ASSERT_EQ(seen.size(), 16u);
    // Last frame's value, though "write" ran before "read last" this frame.
    for (std::uint32_t v : seen) ASSERT_EQ(v, value - 1) << "frame " << value;
    EXPECT_EQ(history.frameIndex(), value);
  }
  EXPECT_EQ(log, (std::vector<std::string>{"write 1", "read 1", "advance 1", "write 2", "read 2",
                                           "advance 2", "write 3", "read 3", "advance 3", "write 4",
                                           "read 4", "advance 4"}));
}

TEST_F(HistoryExecute, AGraphOfAnotherSizeDropsTheContent) {
  // The layer is sized relative to the output this time.
  history = History("relative", {{"value", TextureDesc::sameAsOutput(TextureFormat::r32ui)}});
  frame({8, 8}, 1);
  frame({8, 8}, 2);
  EXPECT_TRUE(validAtSetup);
  frame({12, 8}, 3);
  EXPECT_FALSE(validAtSetup);  // dropped at import, before any pass was set up
  EXPECT_EQ(history.size(), glm::ivec2(12, 8));
  const std::vector<std::uint32_t> seen = frame({12, 8}, 4);
  EXPECT_TRUE(validAtSetup);
  ASSERT_EQ(seen.size(), 96u);
  for (std::uint32_t v : seen) ASSERT_EQ(v, 3u);
  EXPECT_EQ(history.frameIndex(), 4u);  // frames counted, content or not
}

}  // namespace
}  // namespace fovea::graph
