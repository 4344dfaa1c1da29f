#pragma once
// Helpers for the loopback fake trackers: a TCP listener on 127.0.0.1 with
// an ephemeral port, and a frame loop that polls a device like the game does,
// measuring the longest poll().
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/clock.hpp"
#include "engine/gaze/gaze_device.hpp"

namespace fovea::gaze::testing {

class LoopbackListener {
 public:
  explicit LoopbackListener(int port = 0) { listen(port); }
  ~LoopbackListener() { close(); }
  int port() const { return port_; }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  // Listens again on the same port (the tracker "comes back").
  void listen(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    const int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<uint16_t>(port));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0)
      throw std::runtime_error("bind");
    ::listen(fd_, 8);
    socklen_t length = sizeof address;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
  }
  // The next connection, or -1 after timeoutMs.
  int accept(int timeoutMs) {
    pollfd waiting{fd_, POLLIN, 0};
    if (::poll(&waiting, 1, timeoutMs) <= 0) return -1;
    return ::accept(fd_, nullptr, nullptr);
  }

 private:
  int fd_ = -1;
  int port_ = 0;
};

inline void writeAll(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return;  // the client went away; the test notices by its counts
    done += size_t(n);
  }
}

// Reads from fd until `lines` lines ending in "\r\n" arrived or timeoutMs passed.
inline std::string readLines(int fd, int lines, int timeoutMs) {
  std::string got;
  const double deadline = core::steadySeconds() + timeoutMs / 1000.0;
  while (std::count(got.begin(), got.end(), '\n') < lines && core::steadySeconds() < deadline) {
    pollfd waiting{fd, POLLIN, 0};
    if (::poll(&waiting, 1, 10) <= 0) continue;
    char buffer[1024];
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    got.append(buffer, size_t(n));
  }
  return got;
}

// True once the peer closed fd, waiting at most timeoutMs.
inline bool waitPeerClosed(int fd, int timeoutMs) {
  const double deadline = core::steadySeconds() + timeoutMs / 1000.0;
  while (core::steadySeconds() < deadline) {
    pollfd waiting{fd, POLLIN, 0};
    if (::poll(&waiting, 1, 10) <= 0) continue;
    char buffer[256];
    if (::recv(fd, buffer, sizeof buffer, 0) <= 0) return true;
  }
  return false;
}

// Polls the device every 2 ms like a fast frame loop until `done(samples)`
// or timeoutSec; records the longest poll.
struct FrameLoop {
  explicit FrameLoop(GazeDevice& polled) : device(polled) {}
  GazeDevice& device;
  std::vector<GazeSample> samples;
  double longestPollMs = 0.0;
  int polls = 0;
  bool runUntil(const std::function<bool(const std::vector<GazeSample>&)>& done,
                double timeoutSec) {
    const double deadline = core::steadySeconds() + timeoutSec;
    while (core::steadySeconds() < deadline) {
      const core::Stopwatch watch;
      device.poll(samples);
      longestPollMs = std::max(longestPollMs, watch.elapsedMs());
      ++polls;
      if (done(samples)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  }
};

}  // namespace fovea::gaze::testing
