#include "game/tracker_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <regex>
#include <string>
#include <vector>

extern char** environ;

namespace fovea::game {
namespace {

// Generous: a loaded 2-core machine can take seconds to start a process. A
// guard against a tracker that never comes up, not a measurement.
constexpr int kListeningTimeoutMs = 30000;
// Each start serves one stretch between kills; should fovea-walk itself be
// killed, the orphaned tracker ends on its own within the hour.
constexpr const char* kServeSeconds = "3600";

}  // namespace

core::Result<void> TrackerProcess::start() {
  if (running()) return {};
  int pipeFds[2];
  if (::pipe2(pipeFds, O_CLOEXEC) != 0)
    return core::fail("fake tracker: pipe: ", std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDOUT_FILENO);
  std::vector<std::string> args{exe_.string(), "fake-tracker",        "--protocol", "opengaze",
                                "--port",      std::to_string(port_), "--seconds",  kServeSeconds};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const int spawned = ::posix_spawn(&pid_, exe_.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipeFds[1]);
  if (spawned != 0) {
    ::close(pipeFds[0]);
    pid_ = -1;
    return core::fail("fake tracker: cannot start ", exe_.string(), ": ", std::strerror(spawned),
                      " (--tracker-exe names the fovea binary)");
  }
  stdoutFd_ = pipeFds[0];
  ++starts_;

  // Its first line: "fake-tracker: Open Gaze API on 127.0.0.1:PORT for …".
  std::string text;
  const std::regex listening("127\\.0\\.0\\.1:([0-9]+)");
  std::smatch match;
  while (!std::regex_search(text, match, listening)) {
    pollfd readable{stdoutFd_, POLLIN, 0};
    const int ready = ::poll(&readable, 1, kListeningTimeoutMs);
    std::array<char, 256> buffer;
    const ssize_t n = ready > 0 ? ::read(stdoutFd_, buffer.data(), buffer.size()) : -1;
    if (n <= 0) {
      kill();
      return core::fail("fake tracker (", exe_.string(), " fake-tracker --port ", port_,
                        "): ", ready == 0 ? "said nothing for 30 s" : "exited", " before listening",
                        text.empty() ? "" : ", after: " + text);
    }
    text.append(buffer.data(), static_cast<std::size_t>(n));
  }
  port_ = std::stoi(match[1]);
  return {};
}

void TrackerProcess::kill() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  if (stdoutFd_ >= 0) {
    ::close(stdoutFd_);
    stdoutFd_ = -1;
  }
}

}  // namespace fovea::game
