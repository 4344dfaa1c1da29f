#pragma once
// Runs a parser in a forked child whose address space is limited to what it
// uses now plus a margin (setrlimit(RLIMIT_AS)), so that a parser which
// allocates what its input declares dies of bad_alloc (or is killed) instead
// of passing. The child reports the error message the parser returned; the
// parent gets how the child ended and that message.
//
// AddressSanitizer reserves terabytes of shadow memory, so RLIMIT_AS cannot
// be used under it: those builds skip with a reason (the default build runs
// every check).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <new>
#include <string>

namespace fovea::limits_test {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSpaceLimitWorks = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSpaceLimitWorks = false;
#else
constexpr bool kAddressSpaceLimitWorks = true;
#endif
#else
constexpr bool kAddressSpaceLimitWorks = true;
#endif

// 256 MiB above the current use: every input here declares gigabytes.
constexpr std::size_t kMarginBytes = std::size_t(256) << 20;

struct ChildOutcome {
  enum class Kind { errorReturned, parsed, outOfMemory, exception, crashed };
  Kind kind = Kind::crashed;
  std::string message;  // the parser's error, or what went wrong
};

inline std::size_t currentAddressSpaceBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// `parse` returns the parser's error message, or "" when it accepted the input.
inline ChildOutcome runWithBoundedMemory(const std::function<std::string()>& parse) {
  int pipeFds[2];
  if (::pipe(pipeFds) != 0) return {ChildOutcome::Kind::crashed, "pipe() failed"};
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(pipeFds[0]);
    const rlim_t limit = currentAddressSpaceBytes() + kMarginBytes;
    const rlimit bounded{limit, limit};
    int code = 4;
    std::string message = "setrlimit failed";
    if (::setrlimit(RLIMIT_AS, &bounded) == 0) {
      try {
        message = parse();
        code = message.empty() ? 1 : 0;
      } catch (const std::bad_alloc&) {
        message = "std::bad_alloc";
        code = 2;
      } catch (const std::exception& error) {
        message = error.what();
        code = 3;
      }
    }
    std::size_t done = 0;
    while (done < message.size()) {
      const ssize_t n = ::write(pipeFds[1], message.data() + done, message.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    ::_exit(code);
  }
  ::close(pipeFds[1]);
  std::string message;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipeFds[0], buffer, sizeof buffer)) > 0;)
    message.append(buffer, static_cast<std::size_t>(n));
  ::close(pipeFds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status))
    return {ChildOutcome::Kind::crashed,
            "killed by signal " + std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : -1)};
  switch (WEXITSTATUS(status)) {
    case 0: return {ChildOutcome::Kind::errorReturned, message};
    case 1: return {ChildOutcome::Kind::parsed, "the parser accepted the input"};
    case 2: return {ChildOutcome::Kind::outOfMemory, message};
    case 3: return {ChildOutcome::Kind::exception, message};
    default: return {ChildOutcome::Kind::crashed, message};
  }
}

}  // namespace fovea::limits_test

// In a TEST: skips (with the reason) in sanitizer builds, then runs `parse`
// under the limit and expects it to return an error containing `expected`.
#define EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(parse, expected)                               \
  do {                                                                                       \
    if (!::fovea::limits_test::kAddressSpaceLimitWorks)                                      \
      GTEST_SKIP() << "AddressSanitizer reserves more address space than RLIMIT_AS allows; " \
                      "the default build runs this check";                                   \
    const auto outcome = ::fovea::limits_test::runWithBoundedMemory(parse);                  \
    ASSERT_EQ(outcome.kind, ::fovea::limits_test::ChildOutcome::Kind::errorReturned)         \
        << outcome.message;                                                                  \
    EXPECT_NE(outcome.message.find(expected), std::string::npos) << outcome.message;         \
    std::printf("bounded: %s\n", outcome.message.c_str());                                   \
  } while (0)
