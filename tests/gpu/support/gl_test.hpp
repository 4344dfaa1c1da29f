#pragma once
// Shared by every gpu test: the headless EGL context made once by the test
// main. Any GL error reported through KHR_debug fails the running test.
#include "engine/gpu/context.hpp"

namespace fovea::test {

gpu::Context& glContext();

// While alive, GL errors are counted here instead of failing the test (for
// tests that provoke an error on purpose).
class ExpectGlErrors {
 public:
  ExpectGlErrors();
  ~ExpectGlErrors();
  int count() const { return count_; }
  const std::string& lastMessage() const { return last_; }

 private:
  int count_ = 0;
  std::string last_;
};

}  // namespace fovea::test
