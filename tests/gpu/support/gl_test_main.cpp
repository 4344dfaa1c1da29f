#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "engine/core/log.hpp"
#include "engine/gpu/debug.hpp"
#include "engine/gpu/headless_context.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::test {
namespace {

std::unique_ptr<gpu::Context> context;
ExpectGlErrors* expecting = nullptr;

void failOnGlError(const gpu::DebugMessage& message) {
  if (expecting) return;
  ADD_FAILURE() << "GL error"
                << (message.groupPath.empty() ? "" : " in [" + message.groupPath + "]") << ": "
                << message.text;
}

}  // namespace

gpu::Context& glContext() { return *context; }

ExpectGlErrors::ExpectGlErrors() {
  expecting = this;
  gpu::setDebugErrorHandler([this](const gpu::DebugMessage& m) {
    ++count_;
    last_ = m.text;
  });
}

ExpectGlErrors::~ExpectGlErrors() {
  expecting = nullptr;
  gpu::setDebugErrorHandler(failOnGlError);
}

}  // namespace fovea::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // ctest's test discovery only lists tests: no context needed for that.
  if (GTEST_FLAG_GET(list_tests)) return RUN_ALL_TESTS();
  auto context = fovea::gpu::createHeadlessContext({.debugContext = true});
  if (!context) {
    std::fprintf(stderr, "gpu tests: %s\n", context.error().message.c_str());
    return 1;
  }
  fovea::test::context = std::move(*context);
  std::printf("gpu tests on %s\n", fovea::gpu::describe(fovea::test::context->info()).c_str());
  fovea::gpu::enableDebugOutput();
  fovea::gpu::setDebugErrorHandler(fovea::test::failOnGlError);
  const int result = RUN_ALL_TESTS();
  fovea::test::context.reset();
  return result;
}
