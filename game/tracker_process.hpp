#pragma once
// `fovea fake-tracker` as a child process: a real Open Gaze peer on
// loopback that the soak run (game/soak_run.hpp) kills and starts again.
// The first start takes a free port (--port 0) and reads it from the
// tracker's first line; every later start binds that same port again
// (fake-tracker sets SO_REUSEADDR), so the game's device, which knows one
// host and port, reconnects to it.
#include <sys/types.h>

#include <filesystem>

#include "engine/core/result.hpp"

namespace fovea::game {

class TrackerProcess {
 public:
  explicit TrackerProcess(std::filesystem::path foveaExe) : exe_(std::move(foveaExe)) {}
  TrackerProcess(const TrackerProcess&) = delete;
  TrackerProcess& operator=(const TrackerProcess&) = delete;
  ~TrackerProcess() { kill(); }

  // Starts the tracker (on the port of the first start, if there was one)
  // and waits for the line that says it is listening.
  core::Result<void> start();
  // SIGKILL, as a tracker that crashes or loses power: no goodbye on the
  // socket but the kernel's close. Reaps the child. Nothing when not running.
  void kill();

  bool running() const { return pid_ > 0; }
  int port() const { return port_; }
  int starts() const { return starts_; }

 private:
  std::filesystem::path exe_;
  pid_t pid_ = -1;
  int stdoutFd_ = -1;  // the read end of the tracker's stdout, open while it runs
  int port_ = 0;
  int starts_ = 0;
};

}  // namespace fovea::game
