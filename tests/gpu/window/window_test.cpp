// The windowed context: GLFW + GL 4.5 core in a real X window (Xvfb), drawing
// through the render graph into the imported default framebuffer.
#include <gtest/gtest.h>

#include "engine/gpu/debug.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/readback.hpp"
#include "engine/gpu/window.hpp"
#include "engine/graph/executor.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/present.hpp"

namespace fovea::gpu {
namespace {

TEST(Window, GivesAGl45CoreContextAndDrawsThroughTheGraph) {
  auto window = Window::create({.title = "fovea window test", .size = {64, 48}, .vsync = false});
  ASSERT_TRUE(window) << window.error().message;
  const ContextInfo& info = (*window)->info();
  EXPECT_TRUE(info.major > 4 || (info.major == 4 && info.minor >= 5)) << info.version;
  EXPECT_TRUE(info.coreProfile);
  std::printf("%s\n", describe(info).c_str());
  enableDebugOutput();
  std::uint64_t errorsBefore = debugErrorCount();

  const glm::ivec2 size = (*window)->drawableSize();
  ASSERT_EQ(size, glm::ivec2(64, 48));
  Framebuffer screen = Framebuffer::defaultFramebuffer(size.x, size.y);
  graph::Executor executor(info);
  graph::RenderGraph frame(size);
  graph::Texture backbuffer = frame.importFramebuffer("window", screen);
  struct Clear {
    graph::Texture target;
  };
  frame.addPass<Clear>(
      "clear", [&](graph::PassBuilder& b, Clear& d) { d.target = b.write(backbuffer); },
      [](const Clear& d, graph::PassResources& r) {
        r.framebuffer({d.target}).bind();
        glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
      });
  ASSERT_TRUE(frame.compile(executor.limits()));
  ASSERT_EQ(frame.compiled().order.size(), 1u) << "a write to the window is an output";
  ASSERT_TRUE(frame.execute(executor));

  const std::vector<std::uint8_t> pixels =
      readRgba8(Framebuffer::defaultFramebuffer(size.x, size.y), RowOrder::bottomFirst);
  ASSERT_EQ(pixels.size(), 64u * 48u * 4u);
  const std::uint8_t* pixel = &pixels[(10 * 64 + 10) * 4];
  EXPECT_EQ(pixel[0], 0);
  EXPECT_EQ(pixel[1], 255);
  EXPECT_EQ(pixel[2], 0);
  (*window)->swapBuffers();
  (*window)->pollEvents();
  (*window)->setVsync(true);
  EXPECT_FALSE((*window)->shouldClose());
  EXPECT_EQ(debugErrorCount(), errorsBefore);
}

TEST(Window, PresentPassCopiesAPictureOntoTheImportedWindow) {
  auto window = Window::create({.title = "fovea present test", .size = {64, 48}, .vsync = false});
  ASSERT_TRUE(window) << window.error().message;
  enableDebugOutput();
  const std::uint64_t errorsBefore = debugErrorCount();
  const glm::ivec2 size = (*window)->drawableSize();
  Framebuffer screen = Framebuffer::defaultFramebuffer(size.x, size.y);
  graph::Executor executor((*window)->info());
  graph::RenderGraph frame(size);
  struct Fill {
    graph::Texture picture;
  };
  const auto& fill = frame.addPass<Fill>(
      "fill",
      [](graph::PassBuilder& b, Fill& d) {
        d.picture =
            b.write(b.create("picture", graph::TextureDesc::sameAsOutput(TextureFormat::rgba8)));
      },
      [](const Fill& d, graph::PassResources& r) {
        r.framebuffer({d.picture}).bind();
        glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
      });
  passes::addPresentPass(frame, fill.picture, frame.importFramebuffer("window", screen));
  ASSERT_TRUE(frame.compile(executor.limits()));
  ASSERT_EQ(frame.compiled().order.size(), 2u) << "presenting keeps the picture's pass alive";
  ASSERT_TRUE(frame.execute(executor));

  const std::vector<std::uint8_t> pixels = readRgba8(screen, RowOrder::bottomFirst);
  ASSERT_EQ(pixels.size(), 4u * size.x * size.y);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < pixels.size(); i += 4)
    wrong += pixels[i] != 51 || pixels[i + 1] != 102 || pixels[i + 2] != 153;
  EXPECT_EQ(wrong, 0u) << "of " << size.x * size.y << " pixels";
  EXPECT_EQ(debugErrorCount(), errorsBefore);
}

}  // namespace
}  // namespace fovea::gpu
