// Graph buffers on the headless context: a buffer one pass writes is read
// by a later pass's compute shader, beside a buffer the graph uploaded, into
// an imported buffer; values compared with the CPU's, and the pool reused
// across frames.
#include <cstdint>
#include <cstdio>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gpu/buffer.hpp"
#include "engine/gpu/compute.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/executor.hpp"
#include "engine/graph/render_graph.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::graph {
namespace {

// An odd count: the last work group is partly outside it.
constexpr std::uint32_t count = 100;
constexpr std::size_t bytes = count * sizeof(std::uint32_t);

std::vector<std::uint32_t> readBuffer(const gpu::Buffer& buffer) {
  std::vector<std::uint32_t> values(buffer.sizeBytes() / sizeof(std::uint32_t));
  glGetNamedBufferSubData(buffer.id(), 0, static_cast<GLsizeiptr>(buffer.sizeBytes()),
                          values.data());
  return values;
}

std::vector<std::byte> asBytes(const std::vector<std::uint32_t>& values) {
  const auto view = std::as_bytes(std::span(values));
  return {view.begin(), view.end()};
}

class GraphBufferExecute : public ::testing::Test {
 protected:
  void SetUp() override {
    auto program =
        shaders.program({.name = "test_buffer_combine", .computePath = "test/buffer_combine.comp"});
    ASSERT_TRUE(program) << program.error().message;
    combine = *program;
  }

  struct WriteData {
    Buffer written;
  };
  struct CombineData {
    Buffer written, uploaded, combined;
  };

  // One frame: "write" fills a transient with written(i), "combine" reads it
  // and the upload and writes into `target`.
  void addFrame(RenderGraph& graph, Buffer target, std::uint32_t frame) {
    std::vector<std::uint32_t> uploaded(count);
    for (std::uint32_t i = 0; i < count; ++i) uploaded[i] = uploadedValue(i, frame);
    const Buffer upload = graph.uploadBuffer("uploaded", asBytes(uploaded));
    const Buffer written =
        graph
            .addPass<WriteData>(
                "write",
                [&](PassBuilder& b, WriteData& d) {
                  d.written = b.write(b.create("written", BufferDesc{bytes}));
                },
                [frame](const WriteData& d, PassResources& r) {
                  std::vector<std::uint32_t> values(count);
                  for (std::uint32_t i = 0; i < count; ++i) values[i] = writtenValue(i, frame);
                  glNamedBufferSubData(r.buffer(d.written).id(), 0, bytes, values.data());
                })
            .written;
    graph.addPass<CombineData>(
        "combine",
        [&](PassBuilder& b, CombineData& d) {
          d.written = b.read(written, {.minSizeBytes = bytes});
          d.uploaded = b.read(upload, {.minSizeBytes = bytes});
          d.combined = b.write(target);
        },
        [this](const CombineData& d, PassResources& r) {
          combine->use();
          combine->set("count", count);
          glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, r.buffer(d.written).id());
          glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, r.buffer(d.uploaded).id());
          glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, r.buffer(d.combined).id());
          gpu::dispatchCovering({int(count), 1}, {64, 1});
          for (GLuint binding : {0u, 1u, 2u})
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, 0);
        });
  }

  static std::uint32_t writtenValue(std::uint32_t i, std::uint32_t frame) {
    return i * 7u + 1000u * frame;
  }
  static std::uint32_t uploadedValue(std::uint32_t i, std::uint32_t frame) {
    return (i ^ 0x5Au) + 13u * frame;
  }

  gpu::ShaderLibrary shaders;
  const gpu::Program* combine = nullptr;
  Executor executor{test::glContext().info()};
};

TEST_F(GraphBufferExecute, APassReadsTheBufferAnEarlierPassWroteAndTheUploadedOne) {
  gpu::Buffer external("combined", bytes, /*dynamic=*/true);
  for (std::uint32_t frame = 0; frame < 3; ++frame) {
    RenderGraph graph({8, 8});
    addFrame(graph, graph.importBuffer("combined", external), frame);
    ASSERT_TRUE(graph.compile(executor.limits()));
    // The imported buffer is the output: both passes run.
    ASSERT_EQ(graph.compiled().order.size(), 2u) << graph.dump();
    ASSERT_TRUE(graph.execute(executor));
    const auto values = readBuffer(external);
    ASSERT_EQ(values.size(), count);
    int mismatches = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::uint32_t expected = writtenValue(i, frame) * 3u + uploadedValue(i, frame);
      if (values[i] != expected && mismatches++ < 5)
        ADD_FAILURE() << "frame " << frame << " entry " << i << ": " << values[i] << ", expected "
                      << expected;
    }
    EXPECT_EQ(mismatches, 0);
    // "written" and "uploaded" are the same size but both live in "combine": two buffers,
    // the same two every frame.
    EXPECT_EQ(graph.compiled().bufferSlots.size(), 2u);
    EXPECT_EQ(executor.bufferPool().size(), 2u);
    if (frame == 0) std::printf("%s", graph.dump().c_str());
  }
}

TEST_F(GraphBufferExecute, AMarkedOutputBufferCanBeReadAfterTheFrame) {
  RenderGraph graph({8, 8});
  struct Data {
    Buffer out;
  };
  const Buffer out =
      graph
          .addPass<Data>(
              "write",
              [&](PassBuilder& b, Data& d) { d.out = b.write(b.create("out", BufferDesc{bytes})); },
              [](const Data& d, PassResources& r) {
                std::vector<std::uint32_t> values(count, 0xC0FFEEu);
                glNamedBufferSubData(r.buffer(d.out).id(), 0, bytes, values.data());
              })
          .out;
  graph.markOutput(out);
  ASSERT_TRUE(graph.compile(executor.limits()));
  ASSERT_TRUE(graph.execute(executor));
  EXPECT_EQ(readBuffer(graph.outputBuffer(out)), std::vector<std::uint32_t>(count, 0xC0FFEEu));
}

}  // namespace
}  // namespace fovea::graph
