#include <gtest/gtest.h>

#include "engine/gpu/context.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::gpu {
namespace {

TEST(HeadlessContext, IsOpenGL45CoreWithDebugOutput) {
  const ContextInfo& info = test::glContext().info();
  EXPECT_TRUE(info.major > 4 || (info.major == 4 && info.minor >= 5)) << info.version;
  EXPECT_TRUE(info.coreProfile);
  EXPECT_TRUE(info.debugContext);
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_GE(info.maxTextureSize, 4096);
  EXPECT_EQ(test::glContext().drawableSize(), glm::ivec2(0, 0));
  std::printf("%s\n", describe(info).c_str());
}

TEST(HeadlessContext, KnowsSoftwareRasterisers) {
  EXPECT_TRUE(isSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(isSoftwareRenderer("SwiftShader Device (LLVM 10.0.0)"));
  EXPECT_FALSE(isSoftwareRenderer("NVIDIA H100 PCIe/PCIe/SSE2"));
}

}  // namespace
}  // namespace fovea::gpu
