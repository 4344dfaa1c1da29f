#pragma once
// What a fuzz target asserts about a result its parser accepted. Unlike
// assert() it stays on in Release, so the replay ctest (g++, Release) and the
// libFuzzer build both stop on a broken promise: the message names the check
// and the process aborts, which both report as a failure.
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace fovea::fuzz {

[[noreturn]] inline void checkFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: fuzz check failed: %s\n", file, line, condition);
  std::abort();
}

// The input as text (parsers take std::string_view).
inline std::string_view asText(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace fovea::fuzz

#define FUZZ_CHECK(condition) \
  ((condition) ? static_cast<void>(0) : ::fovea::fuzz::checkFailed(#condition, __FILE__, __LINE__))
